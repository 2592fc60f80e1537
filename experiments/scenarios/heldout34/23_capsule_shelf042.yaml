# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 23_capsule_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/23_capsule.obj, mass: 0.416, xy: [0.44, -0.084], yaw: 5.875, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.421, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.361}
method: ellipsoid
