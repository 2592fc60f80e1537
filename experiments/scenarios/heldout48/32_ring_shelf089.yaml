# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 32_ring_shelf089
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/32_ring.stl, mass: 0.057, xy: [0.509, -0.172], yaw: 2.273, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.893, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.353}
method: ellipsoid
