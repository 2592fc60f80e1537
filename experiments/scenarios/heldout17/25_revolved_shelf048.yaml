# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 25_revolved_shelf048
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/25_revolved.obj, mass: 0.32, xy: [0.533, 0.034], yaw: 0.626, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.48, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.364}
method: ellipsoid
