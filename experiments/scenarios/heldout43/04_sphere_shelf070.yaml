# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 04_sphere_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/04_sphere.obj, mass: 0.074, xy: [0.412, -0.232], yaw: 0.346, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.7, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.3}
method: ellipsoid
