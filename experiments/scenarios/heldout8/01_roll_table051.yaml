# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 01_roll_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/01_roll.obj, mass: 0.393, xy: [0.461, -0.195], yaw: 0.08, max_regions: 1}
environment: {kind: table, height: 0.507, distance: 0.284}
method: ellipsoid
