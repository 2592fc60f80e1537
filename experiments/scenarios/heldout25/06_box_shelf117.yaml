# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 06_box_shelf117
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/06_box.obj, mass: 0.203, xy: [0.501, -0.072], yaw: 2.848, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.173, depth: 0.45, width: 0.6, clearance: 0.28, distance: 0.326}
method: ellipsoid
