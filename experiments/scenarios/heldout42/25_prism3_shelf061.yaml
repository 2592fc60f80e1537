# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 25_prism3_shelf061
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/25_prism3.obj, mass: 0.067, xy: [0.525, -0.053], yaw: 3.089, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.606, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.303}
method: ellipsoid
