# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 36_capsule_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/36_capsule.stl, mass: 0.263, xy: [0.413, -0.17], yaw: 1.118, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.415, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.303}
method: ellipsoid
