# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 11_can_shelf061
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/11_can.obj, mass: 0.136, xy: [0.423, -0.034], yaw: 1.605, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.609, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.297}
method: ellipsoid
