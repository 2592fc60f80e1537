# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 36_can_shelf120
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/36_can.stl, mass: 0.162, xy: [0.529, -0.171], yaw: 2.441, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.195, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.341}
method: ellipsoid
