# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 37_ring_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/37_ring.stl, mass: 0.126, xy: [0.443, -0.049], yaw: 4.919, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.011, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.294}
method: ellipsoid
