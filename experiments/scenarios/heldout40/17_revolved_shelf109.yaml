# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 17_revolved_shelf109
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/17_revolved.obj, mass: 0.377, xy: [0.407, -0.023], yaw: 3.145, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.088, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.305}
method: ellipsoid
