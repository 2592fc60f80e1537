# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 27_roll_shelf115
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/27_roll.stl, mass: 0.297, xy: [0.482, 0.013], yaw: 1.726, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.153, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.293}
method: ellipsoid
