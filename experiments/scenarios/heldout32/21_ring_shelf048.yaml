# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 21_ring_shelf048
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/21_ring.stl, mass: 0.102, xy: [0.473, -0.053], yaw: 5.444, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.475, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.365}
method: ellipsoid
