# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 17_ellipsoid_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/17_ellipsoid.obj, mass: 0.093, xy: [0.417, 0.008], yaw: 3.235, max_regions: 1}
environment: {kind: table, height: 0.616, distance: 0.33}
method: ellipsoid
