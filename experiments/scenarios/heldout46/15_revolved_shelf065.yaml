# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 15_revolved_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/15_revolved.obj, mass: 0.326, xy: [0.542, 0.073], yaw: 6.272, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.647, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.363}
method: ellipsoid
