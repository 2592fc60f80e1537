# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 11_sphere_shelf098
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/11_sphere.obj, mass: 0.052, xy: [0.466, -0.107], yaw: 1.654, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.975, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.365}
method: ellipsoid
