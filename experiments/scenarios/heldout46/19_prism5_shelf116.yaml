# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 19_prism5_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/19_prism5.obj, mass: 0.035, xy: [0.447, -0.119], yaw: 5.861, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.155, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.296}
method: ellipsoid
