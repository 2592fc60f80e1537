# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 20_sphere_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/20_sphere.obj, mass: 0.08, xy: [0.514, -0.082], yaw: 0.026, max_regions: 1}
environment: {kind: table, height: 0.723, distance: 0.315}
method: ellipsoid
