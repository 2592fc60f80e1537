# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 02_capsule_lying_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/02_capsule_lying.obj, mass: 0.66, xy: [0.473, 0.034], yaw: 2.014, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.125, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.3}
method: ellipsoid
