# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 22_roll_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/22_roll.stl, mass: 0.532, xy: [0.548, 0.113], yaw: 4.641, max_regions: 1}
environment: {kind: table, height: 0.889, distance: 0.29}
method: ellipsoid
