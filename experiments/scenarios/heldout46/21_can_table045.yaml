# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 21_can_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/21_can.obj, mass: 0.538, xy: [0.472, -0.18], yaw: 5.623, max_regions: 1}
environment: {kind: table, height: 0.451, distance: 0.34}
method: ellipsoid
