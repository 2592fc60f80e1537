# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 35_ring_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/35_ring.obj, mass: 0.043, xy: [0.455, 0.048], yaw: 1.65, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.116, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.337}
method: ellipsoid
