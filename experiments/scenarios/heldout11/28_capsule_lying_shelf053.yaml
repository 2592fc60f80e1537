# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 28_capsule_lying_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/28_capsule_lying.obj, mass: 0.179, xy: [0.451, 0.146], yaw: 3.378, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.53, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.282}
method: ellipsoid
