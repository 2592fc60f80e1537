# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 30_revolved_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/30_revolved.stl, mass: 0.458, xy: [0.515, 0.143], yaw: 5.024, max_regions: 3}
environment: {kind: table, height: 0.551, distance: 0.378}
method: ellipsoid
