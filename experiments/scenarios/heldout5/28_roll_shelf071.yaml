# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 28_roll_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/28_roll.stl, mass: 0.128, xy: [0.532, -0.077], yaw: 0.256, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.71, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.307}
method: ellipsoid
