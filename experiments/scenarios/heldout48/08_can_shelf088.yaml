# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 08_can_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/08_can.obj, mass: 0.432, xy: [0.517, -0.144], yaw: 3.917, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.884, depth: 0.45, width: 0.6, clearance: 0.28, distance: 0.344}
method: ellipsoid
