# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 36_ring_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/36_ring.stl, mass: 0.087, xy: [0.414, 0.002], yaw: 2.614, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.841, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.287}
method: ellipsoid
