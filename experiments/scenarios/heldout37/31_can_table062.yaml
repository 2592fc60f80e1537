# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 31_can_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/31_can.stl, mass: 0.223, xy: [0.467, -0.051], yaw: 5.014, max_regions: 1}
environment: {kind: table, height: 0.621, distance: 0.346}
method: ellipsoid
