# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 34_roll_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/34_roll.stl, mass: 0.152, xy: [0.448, -0.208], yaw: 6.187, max_regions: 1}
environment: {kind: table, height: 0.529, distance: 0.285}
method: ellipsoid
