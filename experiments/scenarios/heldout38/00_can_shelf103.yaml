# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 00_can_shelf103
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/00_can.obj, mass: 0.638, xy: [0.456, 0.117], yaw: 4.046, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.029, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.325}
method: ellipsoid
