# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 27_can_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/27_can.stl, mass: 0.825, xy: [0.461, 0.092], yaw: 5.603, max_regions: 1}
environment: {kind: table, height: 0.643, distance: 0.38}
method: ellipsoid
