# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 38_roll_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/38_roll.stl, mass: 0.306, xy: [0.537, -0.052], yaw: 4.156, max_regions: 1}
environment: {kind: table, height: 0.578, distance: 0.339}
method: ellipsoid
