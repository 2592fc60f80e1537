# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 23_revolved_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/23_revolved.obj, mass: 0.954, xy: [0.541, 0.002], yaw: 4.1, max_regions: 3}
environment: {kind: table, height: 0.559, distance: 0.299}
method: ellipsoid
