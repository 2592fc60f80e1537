# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 27_roll_shelf120
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/27_roll.stl, mass: 0.144, xy: [0.492, 0.147], yaw: 6.125, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.195, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.319}
method: ellipsoid
