# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 37_revolved_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/37_revolved.stl, mass: 0.202, xy: [0.541, 0.112], yaw: 2.222, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.772, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.324}
method: ellipsoid
