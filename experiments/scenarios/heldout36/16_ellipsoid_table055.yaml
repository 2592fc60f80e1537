# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 16_ellipsoid_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/16_ellipsoid.obj, mass: 0.089, xy: [0.506, -0.233], yaw: 6.207, max_regions: 1}
environment: {kind: table, height: 0.552, distance: 0.305}
method: ellipsoid
