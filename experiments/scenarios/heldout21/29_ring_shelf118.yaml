# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 29_ring_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/29_ring.stl, mass: 0.064, xy: [0.497, 0.108], yaw: 2.418, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.175, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.318}
method: ellipsoid
