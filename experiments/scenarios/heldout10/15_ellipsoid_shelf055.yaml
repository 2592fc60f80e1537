# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 15_ellipsoid_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/15_ellipsoid.obj, mass: 0.247, xy: [0.442, 0.087], yaw: 3.17, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.551, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.315}
method: ellipsoid
