# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 03_ellipsoid_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/03_ellipsoid.obj, mass: 0.107, xy: [0.548, -0.112], yaw: 1.314, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.458, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.285}
method: ellipsoid
