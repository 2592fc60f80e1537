# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 11_can_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/11_can.stl, mass: 0.2, xy: [0.448, -0.014], yaw: 0.262, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.425, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.297}
method: ellipsoid
