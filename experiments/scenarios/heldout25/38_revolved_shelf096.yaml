# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 38_revolved_shelf096
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/38_revolved.obj, mass: 0.374, xy: [0.485, 0.127], yaw: 0.177, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.961, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.349}
method: ellipsoid
