# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 13_revolved_shelf109
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/13_revolved.stl, mass: 0.336, xy: [0.539, -0.108], yaw: 5.241, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.091, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.308}
method: ellipsoid
