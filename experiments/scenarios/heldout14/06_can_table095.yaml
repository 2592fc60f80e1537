# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 06_can_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/06_can.stl, mass: 0.259, xy: [0.424, -0.239], yaw: 5.086, max_regions: 1}
environment: {kind: table, height: 0.952, distance: 0.291}
method: ellipsoid
