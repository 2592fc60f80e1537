# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 13_capsule_lying_shelf061
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/13_capsule_lying.stl, mass: 0.112, xy: [0.416, -0.036], yaw: 0.629, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.606, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.281}
method: ellipsoid
