# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 32_box_shelf107
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/32_box.stl, mass: 0.14, xy: [0.49, -0.174], yaw: 5.278, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.069, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.372}
method: ellipsoid
