# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 10_box_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/10_box.stl, mass: 0.192, xy: [0.467, -0.121], yaw: 5.512, max_regions: 1}
environment: {kind: table, height: 0.967, distance: 0.363}
method: ellipsoid
