# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 19_prism8_shelf084
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/19_prism8.obj, mass: 0.399, xy: [0.454, -0.081], yaw: 5.605, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.839, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.3}
method: ellipsoid
