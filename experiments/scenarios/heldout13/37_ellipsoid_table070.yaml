# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 37_ellipsoid_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/37_ellipsoid.obj, mass: 0.224, xy: [0.439, 0.113], yaw: 2.882, max_regions: 1}
environment: {kind: table, height: 0.698, distance: 0.342}
method: ellipsoid
