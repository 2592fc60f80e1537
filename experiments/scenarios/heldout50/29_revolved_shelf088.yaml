# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 29_revolved_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/29_revolved.obj, mass: 0.18, xy: [0.42, 0.123], yaw: 2.258, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.879, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.325}
method: ellipsoid
