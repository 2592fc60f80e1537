# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 19_can_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/19_can.obj, mass: 0.203, xy: [0.403, -0.055], yaw: 0.557, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.901, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.281}
method: ellipsoid
