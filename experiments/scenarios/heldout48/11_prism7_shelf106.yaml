# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 11_prism7_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/11_prism7.obj, mass: 0.414, xy: [0.504, -0.177], yaw: 4.559, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.063, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.341}
method: ellipsoid
