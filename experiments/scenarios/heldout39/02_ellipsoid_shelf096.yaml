# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 02_ellipsoid_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/02_ellipsoid.stl, mass: 0.158, xy: [0.464, -0.219], yaw: 0.402, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.957, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.318}
method: ellipsoid
