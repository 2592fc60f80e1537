# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 22_revolved_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/22_revolved.stl, mass: 0.088, xy: [0.534, -0.216], yaw: 4.911, max_regions: 3}
environment: {kind: table, height: 0.474, distance: 0.337}
method: ellipsoid
