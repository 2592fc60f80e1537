# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 19_roll_shelf081
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/19_roll.stl, mass: 0.148, xy: [0.408, -0.027], yaw: 3.11, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.806, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.28}
method: ellipsoid
