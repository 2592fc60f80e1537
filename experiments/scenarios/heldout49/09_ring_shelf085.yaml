# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 09_ring_shelf085
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/09_ring.stl, mass: 0.03, xy: [0.414, -0.059], yaw: 3.962, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.848, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.323}
method: ellipsoid
