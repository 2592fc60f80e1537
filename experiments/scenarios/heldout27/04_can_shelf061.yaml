# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 04_can_shelf061
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/04_can.obj, mass: 0.633, xy: [0.524, 0.053], yaw: 6.258, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.606, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.298}
method: ellipsoid
