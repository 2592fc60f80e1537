# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 10_ring_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/10_ring.stl, mass: 0.03, xy: [0.475, 0.049], yaw: 5.184, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.06, depth: 0.45, width: 0.6, clearance: 0.28, distance: 0.284}
method: ellipsoid
