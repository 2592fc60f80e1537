# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 26_box_shelf041
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/26_box.obj, mass: 0.133, xy: [0.507, 0.102], yaw: 1.519, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.411, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.29}
method: ellipsoid
