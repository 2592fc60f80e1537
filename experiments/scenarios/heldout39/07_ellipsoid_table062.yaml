# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 07_ellipsoid_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/07_ellipsoid.obj, mass: 0.098, xy: [0.53, -0.272], yaw: 2.132, max_regions: 1}
environment: {kind: table, height: 0.615, distance: 0.356}
method: ellipsoid
