# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 26_ellipsoid_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/26_ellipsoid.stl, mass: 0.058, xy: [0.478, 0.031], yaw: 4.408, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.122, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.315}
method: ellipsoid
