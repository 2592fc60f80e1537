# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 30_ring_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/30_ring.stl, mass: 0.078, xy: [0.445, -0.047], yaw: 2.276, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.934, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.3}
method: ellipsoid
