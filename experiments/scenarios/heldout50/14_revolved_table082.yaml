# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 14_revolved_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/14_revolved.stl, mass: 0.793, xy: [0.493, -0.289], yaw: 5.944, max_regions: 3}
environment: {kind: table, height: 0.822, distance: 0.337}
method: ellipsoid
