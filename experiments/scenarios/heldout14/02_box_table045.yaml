# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 02_box_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/02_box.obj, mass: 0.409, xy: [0.441, -0.226], yaw: 4.709, max_regions: 1}
environment: {kind: table, height: 0.447, distance: 0.311}
method: ellipsoid
