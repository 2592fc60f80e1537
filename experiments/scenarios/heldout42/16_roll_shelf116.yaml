# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 16_roll_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/16_roll.stl, mass: 0.08, xy: [0.433, -0.073], yaw: 0.46, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.157, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.314}
method: ellipsoid
