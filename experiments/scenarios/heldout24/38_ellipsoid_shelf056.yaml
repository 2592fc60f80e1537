# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 38_ellipsoid_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/38_ellipsoid.stl, mass: 0.061, xy: [0.424, -0.13], yaw: 5.75, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.556, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.333}
method: ellipsoid
