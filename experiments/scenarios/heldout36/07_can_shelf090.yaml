# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 07_can_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/07_can.obj, mass: 0.303, xy: [0.521, 0.027], yaw: 5.687, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.895, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.289}
method: ellipsoid
