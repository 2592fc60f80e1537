# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 21_can_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/21_can.stl, mass: 0.14, xy: [0.525, 0.133], yaw: 2.93, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.516, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.302}
method: ellipsoid
