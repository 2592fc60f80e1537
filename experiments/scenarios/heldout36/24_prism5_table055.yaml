# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 24_prism5_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/24_prism5.obj, mass: 0.12, xy: [0.538, -0.112], yaw: 1.193, max_regions: 1}
environment: {kind: table, height: 0.545, distance: 0.294}
method: ellipsoid
