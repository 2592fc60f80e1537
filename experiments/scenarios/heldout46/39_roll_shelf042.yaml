# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 39_roll_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/39_roll.stl, mass: 0.24, xy: [0.466, -0.034], yaw: 3.334, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.423, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.303}
method: ellipsoid
