# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 15_prism5_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/15_prism5.obj, mass: 0.256, xy: [0.517, 0.059], yaw: 4.485, max_regions: 1}
environment: {kind: table, height: 0.444, distance: 0.286}
method: ellipsoid
