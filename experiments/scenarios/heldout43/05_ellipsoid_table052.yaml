# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 05_ellipsoid_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/05_ellipsoid.stl, mass: 0.217, xy: [0.421, 0.134], yaw: 5.267, max_regions: 1}
environment: {kind: table, height: 0.52, distance: 0.346}
method: ellipsoid
