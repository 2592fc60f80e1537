# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 03_ellipsoid_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/03_ellipsoid.obj, mass: 0.094, xy: [0.516, 0.088], yaw: 3.267, max_regions: 1}
environment: {kind: table, height: 0.807, distance: 0.281}
method: ellipsoid
