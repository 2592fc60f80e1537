# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 27_box_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/27_box.obj, mass: 0.094, xy: [0.431, 0.044], yaw: 2.601, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.942, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.303}
method: ellipsoid
