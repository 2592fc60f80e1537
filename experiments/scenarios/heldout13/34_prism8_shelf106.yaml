# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 34_prism8_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/34_prism8.stl, mass: 0.211, xy: [0.541, -0.001], yaw: 6.142, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.059, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.333}
method: ellipsoid
