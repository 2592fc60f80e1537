# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 20_sphere_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/20_sphere.obj, mass: 0.231, xy: [0.481, -0.208], yaw: 1.401, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.083, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.331}
method: ellipsoid
