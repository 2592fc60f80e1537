# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 36_box_shelf048
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/36_box.obj, mass: 0.126, xy: [0.541, -0.037], yaw: 1.968, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.475, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.3}
method: ellipsoid
