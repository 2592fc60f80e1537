# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 09_capsule_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/09_capsule.obj, mass: 0.097, xy: [0.503, -0.178], yaw: 3.892, max_regions: 1}
environment: {kind: table, height: 0.602, distance: 0.346}
method: ellipsoid
