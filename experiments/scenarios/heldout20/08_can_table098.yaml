# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 08_can_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/08_can.obj, mass: 0.519, xy: [0.549, -0.18], yaw: 4.279, max_regions: 1}
environment: {kind: table, height: 0.985, distance: 0.353}
method: ellipsoid
