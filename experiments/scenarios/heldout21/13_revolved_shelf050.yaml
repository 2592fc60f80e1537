# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 13_revolved_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/13_revolved.obj, mass: 0.449, xy: [0.536, -0.2], yaw: 3.001, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.5, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.354}
method: ellipsoid
