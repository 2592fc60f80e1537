# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 20_prism7_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/20_prism7.obj, mass: 0.24, xy: [0.491, -0.036], yaw: 0.058, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.761, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.313}
method: ellipsoid
