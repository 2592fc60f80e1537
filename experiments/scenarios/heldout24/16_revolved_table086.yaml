# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 16_revolved_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/16_revolved.obj, mass: 0.899, xy: [0.472, -0.296], yaw: 5.498, max_regions: 3}
environment: {kind: table, height: 0.862, distance: 0.369}
method: ellipsoid
