# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 38_prism4_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/38_prism4.stl, mass: 0.097, xy: [0.55, -0.065], yaw: 2.479, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.544, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.377}
method: ellipsoid
