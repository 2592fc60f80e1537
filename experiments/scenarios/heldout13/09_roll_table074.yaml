# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 09_roll_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/09_roll.obj, mass: 0.35, xy: [0.53, 0.037], yaw: 1.864, max_regions: 1}
environment: {kind: table, height: 0.744, distance: 0.38}
method: ellipsoid
