# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 11_sphere_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/11_sphere.stl, mass: 0.23, xy: [0.423, -0.146], yaw: 4.905, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.525, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.282}
method: ellipsoid
