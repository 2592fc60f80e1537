# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 27_revolved_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/27_revolved.obj, mass: 0.799, xy: [0.452, -0.142], yaw: 0.508, max_regions: 3}
environment: {kind: table, height: 0.98, distance: 0.362}
method: ellipsoid
