# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 12_ellipsoid_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/12_ellipsoid.obj, mass: 0.074, xy: [0.544, -0.16], yaw: 3.473, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.498, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.343}
method: ellipsoid
