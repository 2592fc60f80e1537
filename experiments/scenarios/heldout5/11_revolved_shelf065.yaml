# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 11_revolved_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/11_revolved.obj, mass: 0.468, xy: [0.462, 0.013], yaw: 1.704, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.647, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.317}
method: ellipsoid
