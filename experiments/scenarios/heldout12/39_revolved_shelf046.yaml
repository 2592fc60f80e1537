# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 39_revolved_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/39_revolved.obj, mass: 0.373, xy: [0.538, 0.038], yaw: 1.355, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.459, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.371}
method: ellipsoid
