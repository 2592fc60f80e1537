# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 35_ring_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/35_ring.stl, mass: 0.036, xy: [0.452, 0.104], yaw: 3.552, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.768, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.333}
method: ellipsoid
