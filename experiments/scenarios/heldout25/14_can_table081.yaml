# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 14_can_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/14_can.stl, mass: 0.094, xy: [0.543, -0.209], yaw: 4.969, max_regions: 1}
environment: {kind: table, height: 0.814, distance: 0.354}
method: ellipsoid
