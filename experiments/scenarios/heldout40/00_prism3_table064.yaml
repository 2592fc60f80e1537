# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 00_prism3_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/00_prism3.obj, mass: 0.104, xy: [0.492, 0.13], yaw: 2.585, max_regions: 1}
environment: {kind: table, height: 0.637, distance: 0.348}
method: ellipsoid
