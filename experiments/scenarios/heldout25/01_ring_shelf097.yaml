# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 01_ring_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/01_ring.stl, mass: 0.054, xy: [0.504, -0.15], yaw: 3.345, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.967, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.359}
method: ellipsoid
