# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 25_ring_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/25_ring.stl, mass: 0.03, xy: [0.441, -0.019], yaw: 4.65, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.842, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.332}
method: ellipsoid
