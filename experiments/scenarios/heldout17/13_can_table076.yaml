# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 13_can_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/13_can.obj, mass: 0.041, xy: [0.541, -0.045], yaw: 2.07, max_regions: 1}
environment: {kind: table, height: 0.761, distance: 0.335}
method: ellipsoid
