# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 16_revolved_shelf091
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/16_revolved.obj, mass: 0.291, xy: [0.45, -0.06], yaw: 1.281, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.912, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.311}
method: ellipsoid
