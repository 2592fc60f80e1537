# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 15_can_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/15_can.obj, mass: 0.194, xy: [0.521, 0.091], yaw: 2.06, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.47, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.308}
method: ellipsoid
