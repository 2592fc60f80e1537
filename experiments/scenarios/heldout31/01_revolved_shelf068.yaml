# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 01_revolved_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/01_revolved.stl, mass: 0.296, xy: [0.487, -0.018], yaw: 5.954, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.683, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.322}
method: ellipsoid
