# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 11_revolved_shelf041
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/11_revolved.stl, mass: 0.196, xy: [0.502, -0.17], yaw: 3.744, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.411, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.366}
method: ellipsoid
