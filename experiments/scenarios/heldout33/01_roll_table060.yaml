# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 01_roll_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/01_roll.obj, mass: 0.064, xy: [0.547, 0.009], yaw: 3.826, max_regions: 1}
environment: {kind: table, height: 0.603, distance: 0.351}
method: ellipsoid
