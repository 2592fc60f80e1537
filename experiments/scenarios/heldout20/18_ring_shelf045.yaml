# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 18_ring_shelf045
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/18_ring.stl, mass: 0.11, xy: [0.506, -0.058], yaw: 0.581, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.449, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.306}
method: ellipsoid
