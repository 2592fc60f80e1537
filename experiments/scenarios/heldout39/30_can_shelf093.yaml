# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 30_can_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/30_can.obj, mass: 0.065, xy: [0.473, -0.219], yaw: 4.509, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.928, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.344}
method: ellipsoid
