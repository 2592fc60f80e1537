# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 21_revolved_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/21_revolved.obj, mass: 0.178, xy: [0.484, -0.013], yaw: 1.748, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.497, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.286}
method: ellipsoid
