# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 06_prism8_table088
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/06_prism8.obj, mass: 0.113, xy: [0.51, -0.056], yaw: 2.572, max_regions: 1}
environment: {kind: table, height: 0.878, distance: 0.313}
method: ellipsoid
