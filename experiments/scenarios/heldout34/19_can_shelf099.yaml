# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 19_can_shelf099
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/19_can.stl, mass: 0.189, xy: [0.466, 0.149], yaw: 3.272, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.991, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.284}
method: ellipsoid
