# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 00_prism8_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/00_prism8.stl, mass: 0.538, xy: [0.449, 0.068], yaw: 5.132, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.161, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.359}
method: ellipsoid
