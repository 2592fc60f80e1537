# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 06_ellipsoid_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/06_ellipsoid.stl, mass: 0.205, xy: [0.537, -0.13], yaw: 4.124, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.928, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.347}
method: ellipsoid
