# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 38_roll_shelf103
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/38_roll.stl, mass: 0.254, xy: [0.496, -0.066], yaw: 1.403, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.027, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.312}
method: ellipsoid
