# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 37_ellipsoid_table083
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/37_ellipsoid.obj, mass: 0.051, xy: [0.535, -0.269], yaw: 6.101, max_regions: 1}
environment: {kind: table, height: 0.828, distance: 0.326}
method: ellipsoid
