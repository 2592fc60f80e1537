# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 11_sphere_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/11_sphere.stl, mass: 0.15, xy: [0.466, -0.215], yaw: 5.369, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.157, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.352}
method: ellipsoid
