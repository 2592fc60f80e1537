# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 32_can_shelf068
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/32_can.obj, mass: 0.135, xy: [0.473, -0.213], yaw: 4.929, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.683, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.286}
method: ellipsoid
