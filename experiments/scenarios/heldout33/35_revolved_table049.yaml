# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 35_revolved_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/35_revolved.obj, mass: 0.357, xy: [0.503, -0.128], yaw: 5.292, max_regions: 3}
environment: {kind: table, height: 0.491, distance: 0.379}
method: ellipsoid
