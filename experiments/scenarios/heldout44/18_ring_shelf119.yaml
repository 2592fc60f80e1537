# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 18_ring_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/18_ring.obj, mass: 0.051, xy: [0.431, 0.005], yaw: 1.726, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.19, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.34}
method: ellipsoid
