# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 14_can_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/14_can.stl, mass: 0.551, xy: [0.472, -0.205], yaw: 4.483, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.163, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.315}
method: ellipsoid
