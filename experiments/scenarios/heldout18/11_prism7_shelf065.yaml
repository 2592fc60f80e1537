# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 11_prism7_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/11_prism7.stl, mass: 0.138, xy: [0.43, -0.206], yaw: 0.577, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.646, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.347}
method: ellipsoid
