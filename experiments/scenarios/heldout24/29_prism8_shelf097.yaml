# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 29_prism8_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/29_prism8.obj, mass: 0.347, xy: [0.473, -0.144], yaw: 3.804, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.966, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.283}
method: ellipsoid
