# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 06_can_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/06_can.obj, mass: 0.413, xy: [0.442, 0.105], yaw: 0.67, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.816, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.305}
method: ellipsoid
