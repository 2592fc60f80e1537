# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 31_roll_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/31_roll.stl, mass: 0.244, xy: [0.546, -0.052], yaw: 4.789, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.468, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.281}
method: ellipsoid
