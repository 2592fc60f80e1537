# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 29_revolved_shelf091
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/29_revolved.stl, mass: 0.18, xy: [0.456, -0.005], yaw: 4.415, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.908, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.338}
method: ellipsoid
