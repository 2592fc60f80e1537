# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 33_ring_shelf103
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/33_ring.obj, mass: 0.045, xy: [0.535, -0.197], yaw: 0.052, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.035, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.328}
method: ellipsoid
