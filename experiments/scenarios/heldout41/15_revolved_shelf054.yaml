# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 15_revolved_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/15_revolved.stl, mass: 0.324, xy: [0.532, 0.064], yaw: 5.33, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.539, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.301}
method: ellipsoid
