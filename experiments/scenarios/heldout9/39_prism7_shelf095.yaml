# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 39_prism7_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/39_prism7.obj, mass: 0.685, xy: [0.478, -0.058], yaw: 6.206, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.952, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.282}
method: ellipsoid
