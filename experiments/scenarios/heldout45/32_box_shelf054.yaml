# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 32_box_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/32_box.stl, mass: 0.145, xy: [0.522, -0.101], yaw: 4.321, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.538, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.375}
method: ellipsoid
