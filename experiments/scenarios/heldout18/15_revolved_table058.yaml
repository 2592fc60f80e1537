# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 15_revolved_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/15_revolved.obj, mass: 0.212, xy: [0.508, -0.166], yaw: 0.684, max_regions: 3}
environment: {kind: table, height: 0.584, distance: 0.375}
method: ellipsoid
