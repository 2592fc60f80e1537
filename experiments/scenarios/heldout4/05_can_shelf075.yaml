# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 05_can_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/05_can.stl, mass: 0.291, xy: [0.545, -0.153], yaw: 6.214, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.754, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.361}
method: ellipsoid
