# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 13_revolved_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/13_revolved.obj, mass: 0.745, xy: [0.47, 0.092], yaw: 6.209, max_regions: 3}
environment: {kind: table, height: 0.632, distance: 0.369}
method: ellipsoid
