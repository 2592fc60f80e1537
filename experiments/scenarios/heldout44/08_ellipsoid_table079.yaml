# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 08_ellipsoid_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/08_ellipsoid.obj, mass: 0.105, xy: [0.472, 0.14], yaw: 3.606, max_regions: 1}
environment: {kind: table, height: 0.791, distance: 0.332}
method: ellipsoid
