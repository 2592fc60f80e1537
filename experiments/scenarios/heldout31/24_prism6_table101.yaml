# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 24_prism6_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/24_prism6.stl, mass: 0.199, xy: [0.505, 0.099], yaw: 0.199, max_regions: 1}
environment: {kind: table, height: 1.006, distance: 0.361}
method: ellipsoid
