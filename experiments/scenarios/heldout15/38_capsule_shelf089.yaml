# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 38_capsule_shelf089
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/38_capsule.stl, mass: 0.191, xy: [0.406, 0.057], yaw: 4.855, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.886, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.303}
method: ellipsoid
