# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 20_revolved_table086
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/20_revolved.obj, mass: 0.417, xy: [0.518, -0.21], yaw: 5.937, max_regions: 3}
environment: {kind: table, height: 0.865, distance: 0.319}
method: ellipsoid
