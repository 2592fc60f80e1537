# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 34_can_shelf059
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/34_can.obj, mass: 0.163, xy: [0.535, -0.067], yaw: 3.175, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.588, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.345}
method: ellipsoid
