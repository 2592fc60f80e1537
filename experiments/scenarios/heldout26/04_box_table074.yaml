# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 04_box_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/04_box.obj, mass: 0.101, xy: [0.457, 0.073], yaw: 2.286, max_regions: 1}
environment: {kind: table, height: 0.741, distance: 0.323}
method: ellipsoid
