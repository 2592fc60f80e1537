# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 14_ring_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/14_ring.obj, mass: 0.131, xy: [0.51, -0.12], yaw: 2.702, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.865, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.37}
method: ellipsoid
