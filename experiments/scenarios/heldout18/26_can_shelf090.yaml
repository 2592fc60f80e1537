# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 26_can_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/26_can.obj, mass: 0.43, xy: [0.448, 0.13], yaw: 6.164, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.902, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.311}
method: ellipsoid
