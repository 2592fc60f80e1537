# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 27_revolved_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/27_revolved.stl, mass: 0.479, xy: [0.532, -0.103], yaw: 2.4, max_regions: 3}
environment: {kind: table, height: 0.68, distance: 0.326}
method: ellipsoid
