# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 11_ellipsoid_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/11_ellipsoid.obj, mass: 0.069, xy: [0.547, -0.17], yaw: 1.84, max_regions: 1}
environment: {kind: table, height: 0.46, distance: 0.358}
method: ellipsoid
