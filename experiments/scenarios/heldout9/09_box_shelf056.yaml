# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 09_box_shelf056
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/09_box.stl, mass: 0.321, xy: [0.532, 0.043], yaw: 0.734, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.564, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.361}
method: ellipsoid
