# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 34_box_shelf091
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/34_box.obj, mass: 0.313, xy: [0.543, 0.008], yaw: 1.784, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.907, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.351}
method: ellipsoid
