# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 13_ring_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/13_ring.obj, mass: 0.077, xy: [0.492, 0.145], yaw: 1.535, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.749, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.337}
method: ellipsoid
