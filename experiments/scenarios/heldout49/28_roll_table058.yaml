# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 28_roll_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/28_roll.stl, mass: 0.441, xy: [0.487, 0.074], yaw: 6.223, max_regions: 1}
environment: {kind: table, height: 0.583, distance: 0.295}
method: ellipsoid
