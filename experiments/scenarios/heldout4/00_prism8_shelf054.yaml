# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 00_prism8_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/00_prism8.stl, mass: 0.399, xy: [0.535, -0.085], yaw: 2.705, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.54, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.334}
method: ellipsoid
