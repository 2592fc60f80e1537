# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 03_sphere_shelf040
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/03_sphere.obj, mass: 0.051, xy: [0.432, -0.143], yaw: 4.65, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.405, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.31}
method: ellipsoid
