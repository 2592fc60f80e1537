# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 27_ellipsoid_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/27_ellipsoid.obj, mass: 0.113, xy: [0.54, -0.167], yaw: 1.331, max_regions: 1}
environment: {kind: table, height: 0.433, distance: 0.295}
method: ellipsoid
