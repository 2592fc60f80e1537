# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 28_revolved_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/28_revolved.stl, mass: 0.485, xy: [0.442, -0.113], yaw: 0.149, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.903, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.307}
method: ellipsoid
