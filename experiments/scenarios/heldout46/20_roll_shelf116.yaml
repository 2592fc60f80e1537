# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 20_roll_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/20_roll.stl, mass: 0.147, xy: [0.454, 0.057], yaw: 3.11, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.162, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.314}
method: ellipsoid
