# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 27_prism8_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/27_prism8.stl, mass: 0.527, xy: [0.504, -0.143], yaw: 5.296, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.096, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.338}
method: ellipsoid
