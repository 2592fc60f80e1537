# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 22_roll_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/22_roll.stl, mass: 0.126, xy: [0.448, -0.198], yaw: 0.9, max_regions: 1}
environment: {kind: table, height: 0.695, distance: 0.286}
method: ellipsoid
