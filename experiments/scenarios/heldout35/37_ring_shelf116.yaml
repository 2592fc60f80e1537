# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 37_ring_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/37_ring.obj, mass: 0.065, xy: [0.5, -0.003], yaw: 5.674, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.158, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.285}
method: ellipsoid
