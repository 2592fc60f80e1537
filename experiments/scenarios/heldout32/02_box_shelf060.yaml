# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 02_box_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/02_box.obj, mass: 0.573, xy: [0.486, 0.034], yaw: 3.103, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.597, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.312}
method: ellipsoid
