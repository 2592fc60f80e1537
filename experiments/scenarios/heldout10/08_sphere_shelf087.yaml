# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 08_sphere_shelf087
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/08_sphere.stl, mass: 0.057, xy: [0.463, 0.052], yaw: 4.545, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.873, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.343}
method: ellipsoid
