# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 00_ring_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/00_ring.stl, mass: 0.061, xy: [0.447, 0.031], yaw: 5.701, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.861, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.292}
method: ellipsoid
