# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 03_ellipsoid_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/03_ellipsoid.stl, mass: 0.102, xy: [0.466, -0.037], yaw: 0.812, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.647, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.329}
method: ellipsoid
