# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 12_box_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/12_box.stl, mass: 0.111, xy: [0.438, -0.135], yaw: 1.47, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.575, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.294}
method: ellipsoid
