# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 33_box_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/33_box.obj, mass: 0.088, xy: [0.537, -0.108], yaw: 5.02, max_regions: 1}
environment: {kind: table, height: 0.903, distance: 0.314}
method: ellipsoid
