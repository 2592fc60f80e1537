# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 25_can_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/25_can.obj, mass: 0.172, xy: [0.435, -0.22], yaw: 2.106, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.16, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.341}
method: ellipsoid
