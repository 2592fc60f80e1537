# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 22_can_shelf114
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/22_can.obj, mass: 0.395, xy: [0.467, -0.062], yaw: 1.268, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.142, depth: 0.45, width: 0.6, clearance: 0.29, distance: 0.357}
method: ellipsoid
