# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 37_capsule_lying_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/37_capsule_lying.obj, mass: 0.425, xy: [0.447, -0.058], yaw: 6.117, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.759, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.327}
method: ellipsoid
