# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 13_capsule_shelf087
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/13_capsule.stl, mass: 0.14, xy: [0.514, -0.195], yaw: 0.441, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.867, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.334}
method: ellipsoid
