# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 38_prism5_shelf119
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/38_prism5.stl, mass: 0.077, xy: [0.447, 0.004], yaw: 1.656, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.193, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.334}
method: ellipsoid
