# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 14_ring_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/14_ring.stl, mass: 0.047, xy: [0.449, -0.089], yaw: 0.788, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.506, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.326}
method: ellipsoid
