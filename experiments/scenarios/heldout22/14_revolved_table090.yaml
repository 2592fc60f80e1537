# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 14_revolved_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/14_revolved.obj, mass: 0.245, xy: [0.449, -0.026], yaw: 2.812, max_regions: 3}
environment: {kind: table, height: 0.905, distance: 0.294}
method: ellipsoid
