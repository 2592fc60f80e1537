# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 15_roll_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/15_roll.obj, mass: 0.47, xy: [0.524, -0.192], yaw: 3.485, max_regions: 1}
environment: {kind: table, height: 0.779, distance: 0.362}
method: ellipsoid
