# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 05_revolved_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/05_revolved.obj, mass: 0.831, xy: [0.447, 0.146], yaw: 1.865, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.104, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.282}
method: ellipsoid
