# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 05_revolved_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/05_revolved.obj, mass: 0.265, xy: [0.473, -0.154], yaw: 5.894, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.65, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.292}
method: ellipsoid
