# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 34_box_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/34_box.obj, mass: 0.155, xy: [0.49, -0.091], yaw: 0.613, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.424, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.378}
method: ellipsoid
