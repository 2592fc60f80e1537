# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 16_box_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/16_box.obj, mass: 0.276, xy: [0.462, -0.065], yaw: 4.934, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.521, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.34}
method: ellipsoid
