# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 08_roll_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/08_roll.obj, mass: 0.341, xy: [0.5, -0.132], yaw: 2.704, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.04, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.304}
method: ellipsoid
