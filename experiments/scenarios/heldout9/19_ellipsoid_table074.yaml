# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 19_ellipsoid_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/19_ellipsoid.obj, mass: 0.121, xy: [0.4, -0.184], yaw: 3.006, max_regions: 1}
environment: {kind: table, height: 0.745, distance: 0.297}
method: ellipsoid
