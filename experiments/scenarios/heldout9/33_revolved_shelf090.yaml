# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 33_revolved_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/33_revolved.stl, mass: 0.445, xy: [0.482, 0.048], yaw: 3.209, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.899, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.375}
method: ellipsoid
