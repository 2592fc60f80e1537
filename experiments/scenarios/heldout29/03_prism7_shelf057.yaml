# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 03_prism7_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/03_prism7.stl, mass: 0.192, xy: [0.534, -0.19], yaw: 2.182, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.571, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.332}
method: ellipsoid
