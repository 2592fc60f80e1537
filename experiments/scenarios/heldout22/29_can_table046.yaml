# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 29_can_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/29_can.obj, mass: 1.2, xy: [0.497, 0.04], yaw: 2.746, max_regions: 1}
environment: {kind: table, height: 0.459, distance: 0.294}
method: ellipsoid
