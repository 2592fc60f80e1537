# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 22_revolved_shelf088
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/22_revolved.stl, mass: 0.264, xy: [0.421, 0.041], yaw: 1.373, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.884, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.295}
method: ellipsoid
