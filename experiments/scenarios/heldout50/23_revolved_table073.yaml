# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 23_revolved_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/23_revolved.obj, mass: 0.774, xy: [0.53, 0.092], yaw: 3.083, max_regions: 3}
environment: {kind: table, height: 0.733, distance: 0.29}
method: ellipsoid
