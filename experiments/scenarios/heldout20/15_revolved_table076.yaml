# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 15_revolved_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/15_revolved.obj, mass: 0.122, xy: [0.491, 0.019], yaw: 3.431, max_regions: 3}
environment: {kind: table, height: 0.757, distance: 0.283}
method: ellipsoid
