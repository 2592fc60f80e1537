# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 30_revolved_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/30_revolved.obj, mass: 0.381, xy: [0.548, 0.118], yaw: 4.66, max_regions: 3}
environment: {kind: table, height: 0.433, distance: 0.328}
method: ellipsoid
