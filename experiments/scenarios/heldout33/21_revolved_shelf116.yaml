# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 21_revolved_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/21_revolved.obj, mass: 0.208, xy: [0.533, -0.171], yaw: 0.828, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.156, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.285}
method: ellipsoid
