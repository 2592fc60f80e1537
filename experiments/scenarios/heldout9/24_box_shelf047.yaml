# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 24_box_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/24_box.stl, mass: 0.124, xy: [0.404, -0.126], yaw: 0.194, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.466, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.312}
method: ellipsoid
