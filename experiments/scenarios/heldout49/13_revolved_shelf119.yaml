# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 13_revolved_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/13_revolved.stl, mass: 0.8, xy: [0.537, 0.133], yaw: 6.197, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.19, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.353}
method: ellipsoid
