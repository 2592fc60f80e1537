# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 18_box_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/18_box.obj, mass: 0.488, xy: [0.433, 0.045], yaw: 2.541, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.133, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.284}
method: ellipsoid
