# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 28_roll_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/28_roll.stl, mass: 0.097, xy: [0.478, 0.062], yaw: 4.242, max_regions: 1}
environment: {kind: table, height: 0.627, distance: 0.356}
method: ellipsoid
