# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 04_roll_shelf111
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/04_roll.stl, mass: 0.043, xy: [0.449, -0.052], yaw: 3.801, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.108, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.29}
method: ellipsoid
