# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 21_can_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/21_can.obj, mass: 0.185, xy: [0.435, 0.118], yaw: 3.674, max_regions: 1}
environment: {kind: table, height: 0.956, distance: 0.305}
method: ellipsoid
