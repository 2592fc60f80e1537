# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 14_ellipsoid_shelf104
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/14_ellipsoid.obj, mass: 0.227, xy: [0.517, 0.09], yaw: 6.277, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.045, depth: 0.45, width: 0.6, clearance: 0.304, distance: 0.295}
method: ellipsoid
