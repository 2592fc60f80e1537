# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 09_revolved_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/09_revolved.stl, mass: 0.725, xy: [0.475, -0.039], yaw: 3.567, max_regions: 3}
environment: {kind: table, height: 0.833, distance: 0.366}
method: ellipsoid
