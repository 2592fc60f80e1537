# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 00_revolved_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/00_revolved.obj, mass: 0.365, xy: [0.458, 0.071], yaw: 5.933, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.515, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.357}
method: ellipsoid
