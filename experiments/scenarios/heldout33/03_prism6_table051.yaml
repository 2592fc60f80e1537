# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 03_prism6_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/03_prism6.obj, mass: 0.362, xy: [0.496, 0.083], yaw: 1.345, max_regions: 1}
environment: {kind: table, height: 0.514, distance: 0.364}
method: ellipsoid
