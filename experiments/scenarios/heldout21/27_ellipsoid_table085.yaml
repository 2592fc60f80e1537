# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 27_ellipsoid_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/27_ellipsoid.stl, mass: 0.066, xy: [0.426, 0.093], yaw: 0.431, max_regions: 1}
environment: {kind: table, height: 0.852, distance: 0.34}
method: ellipsoid
