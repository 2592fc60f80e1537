# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 20_sphere_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/20_sphere.stl, mass: 0.104, xy: [0.487, -0.2], yaw: 0.134, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.498, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.3}
method: ellipsoid
