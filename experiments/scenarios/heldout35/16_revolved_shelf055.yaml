# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 16_revolved_shelf055
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/16_revolved.stl, mass: 0.366, xy: [0.419, 0.03], yaw: 4.409, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.548, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.324}
method: ellipsoid
