# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 35_capsule_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/35_capsule.obj, mass: 0.529, xy: [0.508, -0.163], yaw: 1.733, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.971, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.347}
method: ellipsoid
