# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 33_revolved_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/33_revolved.obj, mass: 0.695, xy: [0.489, -0.09], yaw: 0.283, max_regions: 3}
environment: {kind: table, height: 0.856, distance: 0.334}
method: ellipsoid
