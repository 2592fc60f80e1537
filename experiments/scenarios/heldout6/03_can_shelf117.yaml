# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 03_can_shelf117
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/03_can.stl, mass: 0.068, xy: [0.458, -0.03], yaw: 4.323, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.168, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.327}
method: ellipsoid
