# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 32_can_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/32_can.obj, mass: 0.44, xy: [0.509, -0.189], yaw: 2.605, max_regions: 1}
environment: {kind: table, height: 0.637, distance: 0.335}
method: ellipsoid
