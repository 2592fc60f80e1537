# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 08_revolved_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/08_revolved.obj, mass: 0.268, xy: [0.434, -0.179], yaw: 2.554, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.704, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.29}
method: ellipsoid
