# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 13_sphere_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/13_sphere.stl, mass: 0.087, xy: [0.403, 0.107], yaw: 0.19, max_regions: 1}
environment: {kind: table, height: 0.641, distance: 0.316}
method: ellipsoid
