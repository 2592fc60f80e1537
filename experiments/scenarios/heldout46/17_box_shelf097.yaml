# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 17_box_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/17_box.obj, mass: 0.076, xy: [0.488, -0.173], yaw: 1.857, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.969, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.345}
method: ellipsoid
