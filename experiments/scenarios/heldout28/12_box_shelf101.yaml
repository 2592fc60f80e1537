# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 12_box_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/12_box.stl, mass: 0.348, xy: [0.466, -0.015], yaw: 1.331, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.01, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.298}
method: ellipsoid
