# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 04_box_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/04_box.obj, mass: 0.213, xy: [0.434, -0.038], yaw: 3.518, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.948, depth: 0.45, width: 0.6, clearance: 0.311, distance: 0.307}
method: ellipsoid
