# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 07_capsule_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/07_capsule.stl, mass: 0.095, xy: [0.524, 0.017], yaw: 0.048, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.697, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.332}
method: ellipsoid
