# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 29_roll_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/29_roll.obj, mass: 0.186, xy: [0.492, -0.125], yaw: 1.165, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.946, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.359}
method: ellipsoid
