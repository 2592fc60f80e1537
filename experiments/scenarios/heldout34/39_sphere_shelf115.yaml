# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 39_sphere_shelf115
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/39_sphere.stl, mass: 0.129, xy: [0.483, 0.037], yaw: 3.427, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.147, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.378}
method: ellipsoid
