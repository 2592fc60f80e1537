# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 38_revolved_shelf105
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/38_revolved.stl, mass: 0.507, xy: [0.442, 0.056], yaw: 2.931, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.05, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.317}
method: ellipsoid
