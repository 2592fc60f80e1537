# Held out (thirty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 42) from the distributions stated in its docstring.
name: 36_can_shelf100
robot: talos_hdh
object: {name: experiments/scenarios/heldout38/meshes/36_can.stl, mass: 0.488, xy: [0.514, 0.079], yaw: 3.77, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.005, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.315}
method: ellipsoid
