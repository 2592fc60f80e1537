# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 25_ellipsoid_shelf051
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/25_ellipsoid.stl, mass: 0.154, xy: [0.512, 0.134], yaw: 4.852, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.506, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.359}
method: ellipsoid
