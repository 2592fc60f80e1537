# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 13_revolved_shelf116
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/13_revolved.obj, mass: 0.554, xy: [0.499, 0.064], yaw: 5.294, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.158, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.349}
method: ellipsoid
