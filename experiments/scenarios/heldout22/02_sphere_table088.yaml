# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 02_sphere_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/02_sphere.obj, mass: 0.058, xy: [0.412, -0.123], yaw: 4.365, max_regions: 1}
environment: {kind: table, height: 0.879, distance: 0.321}
method: ellipsoid
