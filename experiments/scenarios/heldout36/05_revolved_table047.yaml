# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 05_revolved_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/05_revolved.stl, mass: 0.34, xy: [0.496, 0.064], yaw: 5.815, max_regions: 3}
environment: {kind: table, height: 0.468, distance: 0.312}
method: ellipsoid
