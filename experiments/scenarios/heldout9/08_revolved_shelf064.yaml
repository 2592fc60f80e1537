# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 08_revolved_shelf064
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/08_revolved.obj, mass: 0.337, xy: [0.422, 0.087], yaw: 0.105, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.645, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.315}
method: ellipsoid
