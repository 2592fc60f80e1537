# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 09_capsule_lying_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/09_capsule_lying.obj, mass: 0.334, xy: [0.492, -0.034], yaw: 6.05, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.015, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.364}
method: ellipsoid
