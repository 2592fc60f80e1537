# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 25_ellipsoid_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/25_ellipsoid.obj, mass: 0.095, xy: [0.484, 0.074], yaw: 5.502, max_regions: 1}
environment: {kind: table, height: 0.887, distance: 0.287}
method: ellipsoid
