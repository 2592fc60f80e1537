# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 38_can_shelf094
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/38_can.obj, mass: 0.194, xy: [0.511, -0.203], yaw: 4.21, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.935, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.337}
method: ellipsoid
