# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 31_ring_shelf061
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/31_ring.obj, mass: 0.03, xy: [0.449, -0.093], yaw: 1.318, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.613, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.308}
method: ellipsoid
