# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 25_ellipsoid_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/25_ellipsoid.obj, mass: 0.322, xy: [0.428, -0.021], yaw: 2.441, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.522, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.32}
method: ellipsoid
