# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 39_can_shelf093
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/39_can.stl, mass: 0.299, xy: [0.431, 0.094], yaw: 2.598, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.93, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.344}
method: ellipsoid
