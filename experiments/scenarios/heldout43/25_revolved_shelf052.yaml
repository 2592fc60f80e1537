# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 25_revolved_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/25_revolved.obj, mass: 0.232, xy: [0.472, 0.037], yaw: 6.281, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.518, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.358}
method: ellipsoid
