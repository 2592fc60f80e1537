# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 23_prism6_shelf049
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/23_prism6.obj, mass: 0.095, xy: [0.403, 0.026], yaw: 2.263, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.494, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.286}
method: ellipsoid
