# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 32_ring_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/32_ring.stl, mass: 0.033, xy: [0.501, -0.146], yaw: 0.886, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.625, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.309}
method: ellipsoid
