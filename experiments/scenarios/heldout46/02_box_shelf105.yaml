# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 02_box_shelf105
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/02_box.stl, mass: 0.264, xy: [0.469, 0.08], yaw: 1.789, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.046, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.303}
method: ellipsoid
