# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 00_ring_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/00_ring.obj, mass: 0.122, xy: [0.494, 0.078], yaw: 4.55, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.876, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.347}
method: ellipsoid
