# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 36_prism4_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/36_prism4.stl, mass: 0.049, xy: [0.468, -0.036], yaw: 1.661, max_regions: 1}
environment: {kind: table, height: 0.969, distance: 0.368}
method: ellipsoid
