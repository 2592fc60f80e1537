# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 03_capsule_shelf063
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/03_capsule.obj, mass: 0.113, xy: [0.459, -0.233], yaw: 4.559, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.63, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.368}
method: ellipsoid
