# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 00_revolved_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/00_revolved.obj, mass: 0.648, xy: [0.471, 0.043], yaw: 3.81, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.752, depth: 0.45, width: 0.6, clearance: 0.28, distance: 0.306}
method: ellipsoid
