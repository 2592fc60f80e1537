# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 06_revolved_shelf098
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/06_revolved.stl, mass: 0.862, xy: [0.488, -0.078], yaw: 4.533, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.983, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.342}
method: ellipsoid
