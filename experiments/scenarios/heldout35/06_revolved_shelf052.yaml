# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 06_revolved_shelf052
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/06_revolved.stl, mass: 0.358, xy: [0.456, -0.154], yaw: 5.059, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.515, depth: 0.45, width: 0.6, clearance: 0.309, distance: 0.281}
method: ellipsoid
