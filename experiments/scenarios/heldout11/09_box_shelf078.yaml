# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 09_box_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/09_box.obj, mass: 0.153, xy: [0.524, -0.153], yaw: 0.075, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.785, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.357}
method: ellipsoid
