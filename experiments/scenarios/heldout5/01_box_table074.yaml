# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 01_box_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/01_box.obj, mass: 0.339, xy: [0.531, 0.137], yaw: 2.712, max_regions: 1}
environment: {kind: table, height: 0.736, distance: 0.379}
method: ellipsoid
