# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 37_box_table095
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/37_box.obj, mass: 0.342, xy: [0.422, -0.136], yaw: 1.151, max_regions: 1}
environment: {kind: table, height: 0.948, distance: 0.324}
method: ellipsoid
