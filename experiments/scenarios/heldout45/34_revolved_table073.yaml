# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 34_revolved_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/34_revolved.stl, mass: 0.191, xy: [0.49, -0.103], yaw: 2.056, max_regions: 3}
environment: {kind: table, height: 0.73, distance: 0.358}
method: ellipsoid
