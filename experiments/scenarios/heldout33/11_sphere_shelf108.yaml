# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 11_sphere_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/11_sphere.obj, mass: 0.316, xy: [0.431, 0.112], yaw: 5.201, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.085, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.293}
method: ellipsoid
