# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 10_box_shelf102
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/10_box.stl, mass: 0.125, xy: [0.504, 0.147], yaw: 4.562, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.024, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.328}
method: ellipsoid
