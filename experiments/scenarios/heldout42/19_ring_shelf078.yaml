# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 19_ring_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/19_ring.obj, mass: 0.06, xy: [0.482, -0.205], yaw: 1.222, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.78, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.281}
method: ellipsoid
