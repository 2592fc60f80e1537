# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 30_revolved_shelf045
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/30_revolved.obj, mass: 0.778, xy: [0.428, -0.076], yaw: 3.867, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.446, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.298}
method: ellipsoid
