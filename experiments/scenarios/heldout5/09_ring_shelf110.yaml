# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 09_ring_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/09_ring.obj, mass: 0.105, xy: [0.465, 0], yaw: 1.695, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.103, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.362}
method: ellipsoid
