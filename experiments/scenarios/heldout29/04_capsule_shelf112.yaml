# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 04_capsule_shelf112
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/04_capsule.stl, mass: 0.089, xy: [0.47, 0.145], yaw: 0.936, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.125, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.294}
method: ellipsoid
