# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 05_ellipsoid_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/05_ellipsoid.obj, mass: 0.219, xy: [0.498, -0.187], yaw: 5.894, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.951, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.3}
method: ellipsoid
