# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 39_roll_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/39_roll.stl, mass: 0.668, xy: [0.487, 0.108], yaw: 0.565, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.08, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.324}
method: ellipsoid
