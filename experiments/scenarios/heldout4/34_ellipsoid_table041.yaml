# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 34_ellipsoid_table041
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/34_ellipsoid.obj, mass: 0.305, xy: [0.519, 0.121], yaw: 5.417, max_regions: 1}
environment: {kind: table, height: 0.411, distance: 0.309}
method: ellipsoid
