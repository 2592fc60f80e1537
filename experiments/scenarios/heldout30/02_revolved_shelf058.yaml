# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 02_revolved_shelf058
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/02_revolved.stl, mass: 0.169, xy: [0.407, 0.111], yaw: 2.924, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.585, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.302}
method: ellipsoid
