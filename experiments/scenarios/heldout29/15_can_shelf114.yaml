# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 15_can_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/15_can.obj, mass: 0.176, xy: [0.511, 0.118], yaw: 4.67, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.142, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.378}
method: ellipsoid
