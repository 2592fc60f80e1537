# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 20_ring_shelf100
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/20_ring.obj, mass: 0.034, xy: [0.493, -0.085], yaw: 6.224, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.996, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.346}
method: ellipsoid
