# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 24_revolved_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/24_revolved.obj, mass: 0.298, xy: [0.534, -0.171], yaw: 0.226, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.572, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.285}
method: ellipsoid
