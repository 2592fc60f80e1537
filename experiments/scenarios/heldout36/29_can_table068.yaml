# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 29_can_table068
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/29_can.obj, mass: 0.358, xy: [0.435, -0.088], yaw: 3.821, max_regions: 1}
environment: {kind: table, height: 0.681, distance: 0.289}
method: ellipsoid
