# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 39_revolved_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/39_revolved.obj, mass: 0.239, xy: [0.497, -0.082], yaw: 3.549, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.422, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.313}
method: ellipsoid
