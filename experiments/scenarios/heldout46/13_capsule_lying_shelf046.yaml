# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 13_capsule_lying_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/13_capsule_lying.obj, mass: 0.188, xy: [0.502, -0.064], yaw: 3.891, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.456, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.291}
method: ellipsoid
