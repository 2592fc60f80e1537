# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 31_prism7_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/31_prism7.obj, mass: 0.148, xy: [0.516, -0.084], yaw: 2.371, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.525, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.341}
method: ellipsoid
