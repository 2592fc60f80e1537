# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 22_can_shelf040
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/22_can.obj, mass: 0.173, xy: [0.447, -0.085], yaw: 6.208, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.404, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.344}
method: ellipsoid
