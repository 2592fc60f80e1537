# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 35_ellipsoid_shelf078
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/35_ellipsoid.obj, mass: 0.275, xy: [0.51, -0.16], yaw: 4.203, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.778, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.295}
method: ellipsoid
