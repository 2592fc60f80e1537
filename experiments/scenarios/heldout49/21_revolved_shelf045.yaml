# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 21_revolved_shelf045
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/21_revolved.obj, mass: 1.19, xy: [0.496, -0.051], yaw: 6.171, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.446, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.338}
method: ellipsoid
