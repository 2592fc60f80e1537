# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 15_revolved_shelf044
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/15_revolved.obj, mass: 0.366, xy: [0.464, 0.123], yaw: 4.568, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.444, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.333}
method: ellipsoid
