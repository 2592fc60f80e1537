# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 37_ellipsoid_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/37_ellipsoid.stl, mass: 0.078, xy: [0.541, -0.075], yaw: 5.305, max_regions: 1}
environment: {kind: table, height: 0.851, distance: 0.364}
method: ellipsoid
