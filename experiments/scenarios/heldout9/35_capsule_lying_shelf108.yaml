# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 35_capsule_lying_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/35_capsule_lying.obj, mass: 0.142, xy: [0.544, -0.013], yaw: 1.818, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.085, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.302}
method: ellipsoid
