# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 05_box_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/05_box.obj, mass: 0.302, xy: [0.479, -0.018], yaw: 2.594, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.598, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.287}
method: ellipsoid
