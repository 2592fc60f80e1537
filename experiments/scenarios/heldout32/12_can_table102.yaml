# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 12_can_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/12_can.obj, mass: 0.37, xy: [0.451, -0.031], yaw: 6.113, max_regions: 1}
environment: {kind: table, height: 1.017, distance: 0.357}
method: ellipsoid
