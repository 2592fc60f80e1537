# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 31_revolved_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/31_revolved.stl, mass: 0.225, xy: [0.514, 0.113], yaw: 4.44, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.191, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.346}
method: ellipsoid
