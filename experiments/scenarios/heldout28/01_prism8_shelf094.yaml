# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 01_prism8_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/01_prism8.obj, mass: 0.03, xy: [0.425, 0.035], yaw: 4.234, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.937, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.29}
method: ellipsoid
