# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 25_roll_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/25_roll.stl, mass: 0.405, xy: [0.511, -0.099], yaw: 0.482, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.965, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.35}
method: ellipsoid
