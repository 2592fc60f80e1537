# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 34_ellipsoid_shelf082
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/34_ellipsoid.stl, mass: 0.291, xy: [0.544, 0.1], yaw: 2.507, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.823, depth: 0.45, width: 0.6, clearance: 0.296, distance: 0.324}
method: ellipsoid
