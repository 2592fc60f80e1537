# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 17_ellipsoid_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/17_ellipsoid.stl, mass: 0.243, xy: [0.481, 0.101], yaw: 0.341, max_regions: 1}
environment: {kind: table, height: 1.018, distance: 0.363}
method: ellipsoid
