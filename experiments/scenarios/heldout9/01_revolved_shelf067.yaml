# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 01_revolved_shelf067
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/01_revolved.stl, mass: 0.48, xy: [0.495, -0.18], yaw: 3.532, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.67, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.36}
method: ellipsoid
