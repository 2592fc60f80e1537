# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 30_roll_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/30_roll.obj, mass: 0.363, xy: [0.479, 0.094], yaw: 2.302, max_regions: 1}
environment: {kind: table, height: 0.44, distance: 0.291}
method: ellipsoid
