# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 12_ring_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/12_ring.stl, mass: 0.171, xy: [0.513, 0.104], yaw: 2.793, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.061, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.35}
method: ellipsoid
