# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 24_can_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/24_can.obj, mass: 0.409, xy: [0.494, 0.096], yaw: 3.951, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.155, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.364}
method: ellipsoid
