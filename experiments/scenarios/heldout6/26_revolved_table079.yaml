# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 26_revolved_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/26_revolved.obj, mass: 0.348, xy: [0.457, -0.265], yaw: 3.41, max_regions: 3}
environment: {kind: table, height: 0.794, distance: 0.334}
method: ellipsoid
