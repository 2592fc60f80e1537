# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 16_capsule_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/16_capsule.obj, mass: 0.297, xy: [0.543, 0.123], yaw: 3.748, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.88, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.356}
method: ellipsoid
