# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 05_revolved_shelf111
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/05_revolved.obj, mass: 0.203, xy: [0.502, -0.079], yaw: 4.113, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.108, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.378}
method: ellipsoid
