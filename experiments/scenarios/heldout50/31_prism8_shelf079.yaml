# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 31_prism8_shelf079
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/31_prism8.stl, mass: 0.195, xy: [0.513, 0.132], yaw: 1.573, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.789, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.295}
method: ellipsoid
