# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 07_capsule_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/07_capsule.obj, mass: 0.222, xy: [0.521, -0.146], yaw: 3.647, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.896, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.329}
method: ellipsoid
