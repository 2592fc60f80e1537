# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 01_ring_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/01_ring.obj, mass: 0.042, xy: [0.453, -0.086], yaw: 2.792, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.012, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.32}
method: ellipsoid
