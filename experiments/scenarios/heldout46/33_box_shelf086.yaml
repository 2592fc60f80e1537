# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 33_box_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/33_box.obj, mass: 0.18, xy: [0.49, 0.14], yaw: 1.085, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.865, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.287}
method: ellipsoid
