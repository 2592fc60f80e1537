# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 19_revolved_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/19_revolved.obj, mass: 0.389, xy: [0.528, -0.217], yaw: 0.382, max_regions: 3}
environment: {kind: table, height: 0.882, distance: 0.328}
method: ellipsoid
