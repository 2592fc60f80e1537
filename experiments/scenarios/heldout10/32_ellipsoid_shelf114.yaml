# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 32_ellipsoid_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/32_ellipsoid.obj, mass: 0.104, xy: [0.457, -0.182], yaw: 6.2, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.142, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.349}
method: ellipsoid
