# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 39_revolved_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/39_revolved.stl, mass: 0.123, xy: [0.493, -0.074], yaw: 0.36, max_regions: 3}
environment: {kind: table, height: 0.934, distance: 0.299}
method: ellipsoid
