# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 19_can_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/19_can.obj, mass: 0.08, xy: [0.401, 0.028], yaw: 3.157, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.558, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.309}
method: ellipsoid
