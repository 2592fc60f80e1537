# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 01_can_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/01_can.obj, mass: 0.453, xy: [0.47, -0.198], yaw: 4.264, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.878, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.281}
method: ellipsoid
