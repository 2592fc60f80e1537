# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 37_ring_shelf098
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/37_ring.stl, mass: 0.046, xy: [0.53, -0.136], yaw: 5.217, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.982, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.318}
method: ellipsoid
