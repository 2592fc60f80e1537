# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 24_capsule_lying_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/24_capsule_lying.obj, mass: 0.047, xy: [0.51, -0.112], yaw: 3.967, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.795, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.375}
method: ellipsoid
