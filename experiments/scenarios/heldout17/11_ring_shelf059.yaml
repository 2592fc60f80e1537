# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 11_ring_shelf059
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/11_ring.obj, mass: 0.037, xy: [0.444, -0.191], yaw: 2.489, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.589, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.356}
method: ellipsoid
