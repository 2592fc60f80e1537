# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 07_ring_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/07_ring.stl, mass: 0.032, xy: [0.514, 0.056], yaw: 3.465, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.696, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.322}
method: ellipsoid
