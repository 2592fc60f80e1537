# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 34_ellipsoid_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/34_ellipsoid.stl, mass: 0.164, xy: [0.485, -0.193], yaw: 0.649, max_regions: 1}
environment: {kind: table, height: 0.734, distance: 0.287}
method: ellipsoid
