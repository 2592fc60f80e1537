# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 19_prism7_table110
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/19_prism7.obj, mass: 0.101, xy: [0.424, -0.217], yaw: 0.254, max_regions: 1}
environment: {kind: table, height: 1.095, distance: 0.283}
method: ellipsoid
