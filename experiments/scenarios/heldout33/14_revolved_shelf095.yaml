# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 14_revolved_shelf095
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/14_revolved.obj, mass: 0.937, xy: [0.483, -0.202], yaw: 2.635, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.95, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.283}
method: ellipsoid
