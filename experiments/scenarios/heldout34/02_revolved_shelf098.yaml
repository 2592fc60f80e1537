# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 02_revolved_shelf098
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/02_revolved.obj, mass: 0.529, xy: [0.534, -0.097], yaw: 3.172, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.981, depth: 0.45, width: 0.6, clearance: 0.294, distance: 0.342}
method: ellipsoid
