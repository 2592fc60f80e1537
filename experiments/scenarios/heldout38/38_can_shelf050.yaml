# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 38_can_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/38_can.obj, mass: 0.3, xy: [0.528, -0.005], yaw: 3.305, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.504, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.336}
method: ellipsoid
