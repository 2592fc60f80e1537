# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 05_ring_shelf073
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/05_ring.stl, mass: 0.077, xy: [0.456, -0.126], yaw: 6.158, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.734, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.348}
method: ellipsoid
