# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 33_roll_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/33_roll.stl, mass: 0.318, xy: [0.466, 0.061], yaw: 0.146, max_regions: 1}
environment: {kind: table, height: 0.816, distance: 0.334}
method: ellipsoid
