# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 13_can_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/13_can.stl, mass: 0.111, xy: [0.405, -0.197], yaw: 1.006, max_regions: 1}
environment: {kind: table, height: 0.445, distance: 0.34}
method: ellipsoid
