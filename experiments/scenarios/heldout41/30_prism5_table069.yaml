# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 30_prism5_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/30_prism5.obj, mass: 0.316, xy: [0.44, 0.031], yaw: 1.028, max_regions: 1}
environment: {kind: table, height: 0.694, distance: 0.326}
method: ellipsoid
