# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 22_can_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/22_can.stl, mass: 0.22, xy: [0.459, 0.031], yaw: 5.207, max_regions: 1}
environment: {kind: table, height: 0.713, distance: 0.355}
method: ellipsoid
