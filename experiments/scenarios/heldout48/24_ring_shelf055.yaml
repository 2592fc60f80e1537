# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 24_ring_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/24_ring.stl, mass: 0.03, xy: [0.475, -0.084], yaw: 2.493, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.553, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.362}
method: ellipsoid
