# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 08_ellipsoid_shelf042
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/08_ellipsoid.obj, mass: 0.167, xy: [0.426, 0.035], yaw: 4.565, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.417, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.335}
method: ellipsoid
