# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 30_can_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/30_can.stl, mass: 0.394, xy: [0.446, 0.12], yaw: 4.627, max_regions: 1}
environment: {kind: table, height: 0.494, distance: 0.368}
method: ellipsoid
