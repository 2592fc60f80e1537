# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 22_ellipsoid_shelf074
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/22_ellipsoid.obj, mass: 0.08, xy: [0.446, 0.009], yaw: 0.968, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.736, depth: 0.45, width: 0.6, clearance: 0.284, distance: 0.285}
method: ellipsoid
