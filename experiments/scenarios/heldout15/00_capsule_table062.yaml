# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 00_capsule_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/00_capsule.stl, mass: 0.461, xy: [0.539, -0.104], yaw: 2.574, max_regions: 1}
environment: {kind: table, height: 0.618, distance: 0.372}
method: ellipsoid
