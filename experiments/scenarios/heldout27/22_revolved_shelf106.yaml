# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 22_revolved_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/22_revolved.obj, mass: 0.191, xy: [0.482, -0.176], yaw: 1.54, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.064, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.354}
method: ellipsoid
