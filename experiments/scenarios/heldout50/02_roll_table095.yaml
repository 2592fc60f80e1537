# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 02_roll_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/02_roll.obj, mass: 0.264, xy: [0.524, -0.196], yaw: 4.011, max_regions: 1}
environment: {kind: table, height: 0.953, distance: 0.361}
method: ellipsoid
