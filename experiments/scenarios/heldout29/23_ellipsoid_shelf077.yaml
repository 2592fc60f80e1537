# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 23_ellipsoid_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/23_ellipsoid.obj, mass: 0.092, xy: [0.499, 0.017], yaw: 4.447, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.772, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.329}
method: ellipsoid
