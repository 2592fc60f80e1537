# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 10_revolved_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/10_revolved.stl, mass: 0.178, xy: [0.495, -0.056], yaw: 1.218, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.925, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.345}
method: ellipsoid
