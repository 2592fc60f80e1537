# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 04_roll_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/04_roll.stl, mass: 0.094, xy: [0.53, 0.111], yaw: 0.507, max_regions: 1}
environment: {kind: table, height: 0.732, distance: 0.358}
method: ellipsoid
