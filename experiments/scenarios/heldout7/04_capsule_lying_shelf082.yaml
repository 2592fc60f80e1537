# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 04_capsule_lying_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/04_capsule_lying.stl, mass: 0.063, xy: [0.477, -0.155], yaw: 0.814, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.816, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.342}
method: ellipsoid
