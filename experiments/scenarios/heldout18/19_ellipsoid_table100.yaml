# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 19_ellipsoid_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/19_ellipsoid.obj, mass: 0.146, xy: [0.496, -0.087], yaw: 3.947, max_regions: 1}
environment: {kind: table, height: 0.997, distance: 0.288}
method: ellipsoid
