# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 38_ellipsoid_shelf109
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/38_ellipsoid.obj, mass: 0.183, xy: [0.467, -0.106], yaw: 4.049, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.09, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.304}
method: ellipsoid
