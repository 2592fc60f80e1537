# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 34_revolved_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/34_revolved.stl, mass: 0.101, xy: [0.509, -0.194], yaw: 5.957, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.58, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.292}
method: ellipsoid
