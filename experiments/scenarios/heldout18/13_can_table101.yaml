# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 13_can_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/13_can.obj, mass: 0.223, xy: [0.468, -0.215], yaw: 4.905, max_regions: 1}
environment: {kind: table, height: 1.01, distance: 0.333}
method: ellipsoid
