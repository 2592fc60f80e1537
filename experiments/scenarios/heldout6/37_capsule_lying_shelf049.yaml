# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 37_capsule_lying_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/37_capsule_lying.obj, mass: 0.188, xy: [0.497, 0.058], yaw: 0.392, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.492, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.356}
method: ellipsoid
