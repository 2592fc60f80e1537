# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 27_revolved_shelf113
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/27_revolved.obj, mass: 0.458, xy: [0.467, 0.069], yaw: 4.195, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.133, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.288}
method: ellipsoid
