# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 39_ellipsoid_shelf057
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/39_ellipsoid.stl, mass: 0.534, xy: [0.494, 0.138], yaw: 1.596, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.57, depth: 0.45, width: 0.6, clearance: 0.285, distance: 0.308}
method: ellipsoid
