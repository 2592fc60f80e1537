# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 29_revolved_shelf041
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/29_revolved.stl, mass: 0.788, xy: [0.409, 0.083], yaw: 0.699, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.413, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.286}
method: ellipsoid
