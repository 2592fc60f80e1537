# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 25_roll_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/25_roll.obj, mass: 0.528, xy: [0.463, 0.011], yaw: 1.398, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.535, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.337}
method: ellipsoid
