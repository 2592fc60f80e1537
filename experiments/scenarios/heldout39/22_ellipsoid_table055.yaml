# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 22_ellipsoid_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/22_ellipsoid.obj, mass: 0.094, xy: [0.5, 0.088], yaw: 1.726, max_regions: 1}
environment: {kind: table, height: 0.552, distance: 0.366}
method: ellipsoid
