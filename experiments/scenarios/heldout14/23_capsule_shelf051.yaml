# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 23_capsule_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/23_capsule.obj, mass: 0.25, xy: [0.534, -0.116], yaw: 6.188, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.514, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.332}
method: ellipsoid
