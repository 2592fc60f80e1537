# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 34_capsule_lying_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/34_capsule_lying.obj, mass: 0.038, xy: [0.471, -0.163], yaw: 0.286, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.158, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.29}
method: ellipsoid
