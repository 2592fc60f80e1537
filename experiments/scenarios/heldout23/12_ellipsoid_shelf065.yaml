# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 12_ellipsoid_shelf065
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/12_ellipsoid.stl, mass: 0.179, xy: [0.469, 0.132], yaw: 3.985, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.648, depth: 0.45, width: 0.6, clearance: 0.292, distance: 0.323}
method: ellipsoid
