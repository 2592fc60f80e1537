# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 28_ellipsoid_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/28_ellipsoid.obj, mass: 0.053, xy: [0.514, -0.091], yaw: 2.296, max_regions: 1}
environment: {kind: table, height: 0.613, distance: 0.347}
method: ellipsoid
