# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 12_can_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/12_can.obj, mass: 0.127, xy: [0.48, 0.006], yaw: 3.181, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.942, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.342}
method: ellipsoid
