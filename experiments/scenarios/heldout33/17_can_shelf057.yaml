# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 17_can_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/17_can.stl, mass: 0.082, xy: [0.538, -0.095], yaw: 1.865, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.573, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.28}
method: ellipsoid
