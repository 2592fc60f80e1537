# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 21_prism7_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/21_prism7.stl, mass: 0.134, xy: [0.407, 0.12], yaw: 0.043, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.925, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.308}
method: ellipsoid
