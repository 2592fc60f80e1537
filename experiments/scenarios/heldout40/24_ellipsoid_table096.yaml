# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 24_ellipsoid_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/24_ellipsoid.stl, mass: 0.203, xy: [0.499, -0.107], yaw: 0.388, max_regions: 1}
environment: {kind: table, height: 0.964, distance: 0.352}
method: ellipsoid
