# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 03_ellipsoid_shelf073
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/03_ellipsoid.stl, mass: 0.292, xy: [0.409, -0.168], yaw: 2.126, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.733, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.313}
method: ellipsoid
