# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 26_revolved_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/26_revolved.obj, mass: 0.24, xy: [0.403, -0.068], yaw: 1.535, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.547, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.28}
method: ellipsoid
