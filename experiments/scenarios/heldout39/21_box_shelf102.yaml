# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 21_box_shelf102
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/21_box.obj, mass: 0.099, xy: [0.456, -0.151], yaw: 0.187, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.025, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.293}
method: ellipsoid
