# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 04_prism7_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/04_prism7.stl, mass: 0.041, xy: [0.548, -0.113], yaw: 4.642, max_regions: 1}
environment: {kind: table, height: 0.66, distance: 0.302}
method: ellipsoid
