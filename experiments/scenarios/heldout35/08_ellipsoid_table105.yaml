# Held out (thirty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 39) from the distributions stated in its docstring.
name: 08_ellipsoid_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout35/meshes/08_ellipsoid.obj, mass: 0.139, xy: [0.538, -0.047], yaw: 4.826, max_regions: 1}
environment: {kind: table, height: 1.054, distance: 0.282}
method: ellipsoid
