# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 17_revolved_shelf063
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/17_revolved.obj, mass: 0.277, xy: [0.531, -0.067], yaw: 5.628, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.628, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.304}
method: ellipsoid
