# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 31_prism4_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/31_prism4.obj, mass: 0.116, xy: [0.482, -0.246], yaw: 0.546, max_regions: 1}
environment: {kind: table, height: 0.634, distance: 0.326}
method: ellipsoid
