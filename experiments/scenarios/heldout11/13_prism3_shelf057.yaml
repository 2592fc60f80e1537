# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 13_prism3_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/13_prism3.stl, mass: 0.201, xy: [0.459, -0.007], yaw: 2.508, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.567, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.326}
method: ellipsoid
