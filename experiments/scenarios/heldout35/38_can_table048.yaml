# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 38_can_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/38_can.stl, mass: 0.351, xy: [0.468, -0.079], yaw: 3.314, max_regions: 1}
environment: {kind: table, height: 0.48, distance: 0.353}
method: ellipsoid
