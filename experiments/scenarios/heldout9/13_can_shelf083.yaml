# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 13_can_shelf083
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/13_can.obj, mass: 0.584, xy: [0.411, 0.052], yaw: 3.168, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.834, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.313}
method: ellipsoid
