# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 26_roll_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/26_roll.stl, mass: 0.115, xy: [0.544, 0.004], yaw: 4.813, max_regions: 1}
environment: {kind: table, height: 0.434, distance: 0.336}
method: ellipsoid
