# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 33_prism7_shelf115
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/33_prism7.stl, mass: 0.325, xy: [0.455, 0.09], yaw: 3.071, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.148, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.3}
method: ellipsoid
