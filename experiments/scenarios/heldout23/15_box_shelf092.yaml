# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 15_box_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/15_box.obj, mass: 0.055, xy: [0.419, -0.097], yaw: 0.893, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.917, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.295}
method: ellipsoid
