# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 36_revolved_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/36_revolved.stl, mass: 0.332, xy: [0.459, -0.181], yaw: 5.303, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.754, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.309}
method: ellipsoid
