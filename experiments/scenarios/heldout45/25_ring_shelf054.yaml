# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 25_ring_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/25_ring.stl, mass: 0.052, xy: [0.412, -0.005], yaw: 4.221, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.539, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.299}
method: ellipsoid
