# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 25_ellipsoid_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/25_ellipsoid.stl, mass: 0.096, xy: [0.533, -0.041], yaw: 1.279, max_regions: 1}
environment: {kind: table, height: 0.965, distance: 0.352}
method: ellipsoid
