# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 21_capsule_shelf043
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/21_capsule.stl, mass: 0.069, xy: [0.463, -0.147], yaw: 0.141, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.428, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.342}
method: ellipsoid
