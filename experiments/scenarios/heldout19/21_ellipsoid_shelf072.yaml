# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 21_ellipsoid_shelf072
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/21_ellipsoid.stl, mass: 0.177, xy: [0.521, 0.009], yaw: 1.523, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.715, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.323}
method: ellipsoid
