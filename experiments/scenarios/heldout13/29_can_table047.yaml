# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 29_can_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/29_can.obj, mass: 0.251, xy: [0.475, 0.132], yaw: 0.197, max_regions: 1}
environment: {kind: table, height: 0.469, distance: 0.362}
method: ellipsoid
