# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 19_roll_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/19_roll.stl, mass: 0.61, xy: [0.508, -0.102], yaw: 4.506, max_regions: 1}
environment: {kind: table, height: 0.976, distance: 0.302}
method: ellipsoid
