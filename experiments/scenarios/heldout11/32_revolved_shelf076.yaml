# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 32_revolved_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/32_revolved.obj, mass: 0.407, xy: [0.537, -0.122], yaw: 3.224, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.764, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.374}
method: ellipsoid
