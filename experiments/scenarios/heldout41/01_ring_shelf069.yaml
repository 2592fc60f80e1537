# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 01_ring_shelf069
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/01_ring.stl, mass: 0.045, xy: [0.47, 0.126], yaw: 1.997, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.689, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.328}
method: ellipsoid
