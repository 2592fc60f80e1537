# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 04_capsule_lying_shelf117
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/04_capsule_lying.obj, mass: 0.047, xy: [0.462, -0.109], yaw: 2.794, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.173, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.302}
method: ellipsoid
