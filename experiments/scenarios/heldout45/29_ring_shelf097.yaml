# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 29_ring_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/29_ring.obj, mass: 0.052, xy: [0.529, 0.103], yaw: 4.566, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.97, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.364}
method: ellipsoid
