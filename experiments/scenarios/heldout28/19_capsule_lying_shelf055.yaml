# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 19_capsule_lying_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/19_capsule_lying.stl, mass: 0.268, xy: [0.438, -0.013], yaw: 0.912, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.547, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.298}
method: ellipsoid
