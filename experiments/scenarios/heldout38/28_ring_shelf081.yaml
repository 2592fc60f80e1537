# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 28_ring_shelf081
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/28_ring.stl, mass: 0.035, xy: [0.48, -0.002], yaw: 0.095, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.809, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.378}
method: ellipsoid
