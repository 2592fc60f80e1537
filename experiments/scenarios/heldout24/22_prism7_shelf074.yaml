# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 22_prism7_shelf074
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/22_prism7.stl, mass: 0.164, xy: [0.405, -0.231], yaw: 6.278, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.739, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.28}
method: ellipsoid
