# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 16_prism4_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/16_prism4.stl, mass: 0.387, xy: [0.507, -0.297], yaw: 3.334, max_regions: 1}
environment: {kind: table, height: 1.081, distance: 0.295}
method: ellipsoid
