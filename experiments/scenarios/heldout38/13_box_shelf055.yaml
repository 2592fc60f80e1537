# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 13_box_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/13_box.obj, mass: 0.157, xy: [0.482, -0.056], yaw: 0.052, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.554, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.346}
method: ellipsoid
