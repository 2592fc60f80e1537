# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 25_capsule_lying_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/25_capsule_lying.obj, mass: 0.126, xy: [0.504, -0.139], yaw: 2.827, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.189, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.347}
method: ellipsoid
