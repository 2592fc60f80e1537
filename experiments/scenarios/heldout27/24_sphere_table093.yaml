# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 24_sphere_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/24_sphere.obj, mass: 0.03, xy: [0.497, -0.118], yaw: 2.718, max_regions: 1}
environment: {kind: table, height: 0.93, distance: 0.345}
method: ellipsoid
