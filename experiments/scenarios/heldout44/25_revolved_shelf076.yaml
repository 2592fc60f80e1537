# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 25_revolved_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/25_revolved.obj, mass: 0.26, xy: [0.545, -0.011], yaw: 4.64, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.764, depth: 0.45, width: 0.6, clearance: 0.281, distance: 0.319}
method: ellipsoid
