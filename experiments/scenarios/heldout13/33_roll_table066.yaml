# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 33_roll_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/33_roll.obj, mass: 0.185, xy: [0.517, -0.263], yaw: 3.621, max_regions: 1}
environment: {kind: table, height: 0.656, distance: 0.356}
method: ellipsoid
