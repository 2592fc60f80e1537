# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 03_ring_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/03_ring.stl, mass: 0.034, xy: [0.538, -0.187], yaw: 4.758, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.766, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.377}
method: ellipsoid
