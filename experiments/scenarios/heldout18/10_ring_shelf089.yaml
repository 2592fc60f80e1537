# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 10_ring_shelf089
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/10_ring.obj, mass: 0.113, xy: [0.443, 0.098], yaw: 4.965, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.893, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.32}
method: ellipsoid
