# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 22_can_shelf045
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/22_can.obj, mass: 0.172, xy: [0.509, 0.054], yaw: 0.614, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.452, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.3}
method: ellipsoid
