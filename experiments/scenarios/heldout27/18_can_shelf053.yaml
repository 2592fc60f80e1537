# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 18_can_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/18_can.stl, mass: 0.518, xy: [0.494, -0.104], yaw: 5.334, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.529, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.326}
method: ellipsoid
