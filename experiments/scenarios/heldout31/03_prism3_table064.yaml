# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 03_prism3_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/03_prism3.obj, mass: 0.13, xy: [0.431, -0.163], yaw: 3.007, max_regions: 1}
environment: {kind: table, height: 0.638, distance: 0.294}
method: ellipsoid
