# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 37_ellipsoid_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/37_ellipsoid.stl, mass: 0.129, xy: [0.514, -0.244], yaw: 1.294, max_regions: 1}
environment: {kind: table, height: 0.454, distance: 0.343}
method: ellipsoid
