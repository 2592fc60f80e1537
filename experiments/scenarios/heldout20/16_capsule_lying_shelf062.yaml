# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 16_capsule_lying_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/16_capsule_lying.obj, mass: 0.09, xy: [0.51, -0.176], yaw: 3.492, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.618, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.339}
method: ellipsoid
