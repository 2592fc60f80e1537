# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 29_prism4_shelf060
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/29_prism4.stl, mass: 0.254, xy: [0.453, 0.03], yaw: 6.134, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.596, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.323}
method: ellipsoid
