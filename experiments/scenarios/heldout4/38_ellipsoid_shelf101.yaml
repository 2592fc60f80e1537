# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 38_ellipsoid_shelf101
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/38_ellipsoid.stl, mass: 0.194, xy: [0.453, -0.156], yaw: 2.788, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.012, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.328}
method: ellipsoid
