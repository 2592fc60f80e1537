# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 26_ellipsoid_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/26_ellipsoid.stl, mass: 0.131, xy: [0.511, -0.028], yaw: 2.137, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.678, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.367}
method: ellipsoid
