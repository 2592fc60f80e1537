# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 22_ellipsoid_shelf111
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/22_ellipsoid.stl, mass: 0.272, xy: [0.431, -0.063], yaw: 1.37, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.109, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.306}
method: ellipsoid
