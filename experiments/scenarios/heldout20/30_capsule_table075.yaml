# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 30_capsule_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/30_capsule.stl, mass: 0.161, xy: [0.529, 0.088], yaw: 2.718, max_regions: 1}
environment: {kind: table, height: 0.753, distance: 0.325}
method: ellipsoid
