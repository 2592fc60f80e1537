# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 21_prism6_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/21_prism6.obj, mass: 0.074, xy: [0.494, -0.052], yaw: 0.474, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.9, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.358}
method: ellipsoid
