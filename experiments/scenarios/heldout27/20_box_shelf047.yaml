# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 20_box_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/20_box.obj, mass: 0.123, xy: [0.402, 0.124], yaw: 0.368, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.474, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.292}
method: ellipsoid
