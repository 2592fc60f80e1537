# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 18_box_shelf102
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/18_box.stl, mass: 0.144, xy: [0.542, 0.014], yaw: 2.141, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.017, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.31}
method: ellipsoid
