# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 31_can_shelf045
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/31_can.obj, mass: 0.304, xy: [0.499, -0.056], yaw: 5.305, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.452, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.356}
method: ellipsoid
