# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 05_can_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/05_can.obj, mass: 0.135, xy: [0.47, 0.008], yaw: 5.449, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.568, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.342}
method: ellipsoid
