# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 26_can_shelf073
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/26_can.obj, mass: 1.148, xy: [0.485, 0.092], yaw: 5.501, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.733, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.306}
method: ellipsoid
