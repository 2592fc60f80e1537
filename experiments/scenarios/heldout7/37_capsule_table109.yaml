# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 37_capsule_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/37_capsule.stl, mass: 0.137, xy: [0.539, 0.142], yaw: 0.84, max_regions: 1}
environment: {kind: table, height: 1.094, distance: 0.353}
method: ellipsoid
