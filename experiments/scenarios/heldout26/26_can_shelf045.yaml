# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 26_can_shelf045
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/26_can.obj, mass: 0.365, xy: [0.545, -0.204], yaw: 3.995, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.452, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.369}
method: ellipsoid
