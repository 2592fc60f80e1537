# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 33_revolved_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/33_revolved.stl, mass: 0.276, xy: [0.446, -0.039], yaw: 2.713, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.445, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.318}
method: ellipsoid
