# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 04_prism8_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/04_prism8.obj, mass: 0.141, xy: [0.548, 0.056], yaw: 1.691, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.161, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.34}
method: ellipsoid
