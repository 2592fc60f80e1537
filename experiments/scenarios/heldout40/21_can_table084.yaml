# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 21_can_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/21_can.obj, mass: 0.5, xy: [0.435, -0.261], yaw: 0.3, max_regions: 1}
environment: {kind: table, height: 0.837, distance: 0.34}
method: ellipsoid
