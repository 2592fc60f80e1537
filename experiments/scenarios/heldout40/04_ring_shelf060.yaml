# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 04_ring_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/04_ring.obj, mass: 0.03, xy: [0.48, -0.169], yaw: 0.695, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.596, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.362}
method: ellipsoid
