# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 32_can_shelf107
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/32_can.stl, mass: 0.569, xy: [0.468, 0.073], yaw: 5.46, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.073, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.357}
method: ellipsoid
