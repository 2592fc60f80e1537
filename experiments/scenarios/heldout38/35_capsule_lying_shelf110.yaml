# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 35_capsule_lying_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/35_capsule_lying.obj, mass: 0.711, xy: [0.536, 0.098], yaw: 1.861, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.097, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.3}
method: ellipsoid
