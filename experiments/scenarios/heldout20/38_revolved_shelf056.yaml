# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 38_revolved_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/38_revolved.obj, mass: 0.26, xy: [0.477, 0.088], yaw: 4.887, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.556, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.303}
method: ellipsoid
