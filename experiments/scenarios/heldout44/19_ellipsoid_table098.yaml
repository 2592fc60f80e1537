# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 19_ellipsoid_table098
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/19_ellipsoid.obj, mass: 0.25, xy: [0.501, -0.236], yaw: 0.364, max_regions: 1}
environment: {kind: table, height: 0.978, distance: 0.361}
method: ellipsoid
