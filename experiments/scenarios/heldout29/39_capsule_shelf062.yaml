# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 39_capsule_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/39_capsule.stl, mass: 0.377, xy: [0.43, 0.066], yaw: 2.714, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.619, depth: 0.45, width: 0.6, clearance: 0.306, distance: 0.355}
method: ellipsoid
