# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 32_prism6_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/32_prism6.stl, mass: 0.206, xy: [0.44, 0.092], yaw: 1.546, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.496, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.324}
method: ellipsoid
