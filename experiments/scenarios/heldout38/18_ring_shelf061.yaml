# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 18_ring_shelf061
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/18_ring.stl, mass: 0.055, xy: [0.547, -0.006], yaw: 3.405, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.608, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.283}
method: ellipsoid
