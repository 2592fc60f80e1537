# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 28_capsule_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/28_capsule.obj, mass: 0.119, xy: [0.523, -0.082], yaw: 5.707, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.552, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.371}
method: ellipsoid
