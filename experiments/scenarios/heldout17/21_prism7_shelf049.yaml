# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 21_prism7_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/21_prism7.obj, mass: 0.095, xy: [0.413, 0.01], yaw: 2.836, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.492, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.318}
method: ellipsoid
