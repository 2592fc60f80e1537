# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 36_ring_shelf098
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/36_ring.obj, mass: 0.041, xy: [0.462, -0.074], yaw: 0.415, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.975, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.296}
method: ellipsoid
