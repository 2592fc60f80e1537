# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 14_prism4_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/14_prism4.stl, mass: 0.15, xy: [0.45, -0.155], yaw: 5.262, max_regions: 1}
environment: {kind: table, height: 0.619, distance: 0.284}
method: ellipsoid
