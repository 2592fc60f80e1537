# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 22_ellipsoid_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/22_ellipsoid.obj, mass: 0.184, xy: [0.518, -0.089], yaw: 2.894, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.817, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.319}
method: ellipsoid
