# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 22_ellipsoid_shelf085
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/22_ellipsoid.obj, mass: 0.103, xy: [0.436, 0.049], yaw: 1.621, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.851, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.288}
method: ellipsoid
