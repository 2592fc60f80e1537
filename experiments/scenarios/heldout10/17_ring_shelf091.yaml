# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 17_ring_shelf091
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/17_ring.stl, mass: 0.073, xy: [0.456, 0.115], yaw: 3.893, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.908, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.341}
method: ellipsoid
