# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 06_can_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/06_can.obj, mass: 0.303, xy: [0.482, -0.129], yaw: 6.036, max_regions: 1}
environment: {kind: table, height: 0.817, distance: 0.341}
method: ellipsoid
