# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 36_ring_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/36_ring.obj, mass: 0.035, xy: [0.53, 0.052], yaw: 5.525, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.04, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.32}
method: ellipsoid
