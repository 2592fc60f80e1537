# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 35_revolved_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/35_revolved.obj, mass: 0.197, xy: [0.548, -0.176], yaw: 5.134, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.567, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.343}
method: ellipsoid
