# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 00_ring_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/00_ring.stl, mass: 0.037, xy: [0.517, 0.08], yaw: 3.488, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.676, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.378}
method: ellipsoid
