# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 03_roll_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/03_roll.stl, mass: 0.65, xy: [0.524, -0.049], yaw: 0.675, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.545, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.294}
method: ellipsoid
