# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 18_capsule_shelf072
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/18_capsule.obj, mass: 0.628, xy: [0.531, -0.228], yaw: 3.242, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.725, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.285}
method: ellipsoid
