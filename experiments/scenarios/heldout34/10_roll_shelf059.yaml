# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 10_roll_shelf059
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/10_roll.stl, mass: 0.333, xy: [0.472, 0.039], yaw: 1.782, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.589, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.353}
method: ellipsoid
