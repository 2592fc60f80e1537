# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 35_roll_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/35_roll.stl, mass: 0.107, xy: [0.506, -0.084], yaw: 1.292, max_regions: 1}
environment: {kind: table, height: 1.063, distance: 0.31}
method: ellipsoid
