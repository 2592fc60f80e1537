# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 12_sphere_shelf071
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/12_sphere.obj, mass: 0.243, xy: [0.504, 0.022], yaw: 4.213, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.708, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.372}
method: ellipsoid
