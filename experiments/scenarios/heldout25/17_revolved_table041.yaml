# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 17_revolved_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/17_revolved.stl, mass: 0.493, xy: [0.414, -0.247], yaw: 4.553, max_regions: 3}
environment: {kind: table, height: 0.409, distance: 0.322}
method: ellipsoid
