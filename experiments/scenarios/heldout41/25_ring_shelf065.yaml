# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 25_ring_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/25_ring.obj, mass: 0.047, xy: [0.536, 0.061], yaw: 5.328, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.654, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.295}
method: ellipsoid
