# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 21_ring_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/21_ring.obj, mass: 0.038, xy: [0.417, 0.045], yaw: 0.399, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.876, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.307}
method: ellipsoid
