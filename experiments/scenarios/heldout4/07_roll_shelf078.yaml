# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 07_roll_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/07_roll.stl, mass: 0.158, xy: [0.518, -0.139], yaw: 4.842, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.784, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.373}
method: ellipsoid
