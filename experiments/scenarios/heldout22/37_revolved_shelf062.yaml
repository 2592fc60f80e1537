# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 37_revolved_shelf062
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/37_revolved.stl, mass: 0.328, xy: [0.549, 0.145], yaw: 2.241, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.625, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.379}
method: ellipsoid
