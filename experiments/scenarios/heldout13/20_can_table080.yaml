# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 20_can_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/20_can.stl, mass: 0.903, xy: [0.55, -0.064], yaw: 0.12, max_regions: 1}
environment: {kind: table, height: 0.805, distance: 0.306}
method: ellipsoid
