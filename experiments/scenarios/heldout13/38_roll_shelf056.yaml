# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 38_roll_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/38_roll.stl, mass: 0.03, xy: [0.543, -0.215], yaw: 4.775, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.556, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.312}
method: ellipsoid
