# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 14_ellipsoid_shelf073
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/14_ellipsoid.stl, mass: 0.082, xy: [0.42, 0.035], yaw: 4.273, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.734, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.318}
method: ellipsoid
