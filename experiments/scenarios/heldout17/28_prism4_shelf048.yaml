# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 28_prism4_shelf048
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/28_prism4.stl, mass: 0.145, xy: [0.407, 0.148], yaw: 6.121, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.482, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.281}
method: ellipsoid
