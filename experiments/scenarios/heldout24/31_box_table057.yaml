# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 31_box_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/31_box.obj, mass: 0.396, xy: [0.482, 0.133], yaw: 2.703, max_regions: 1}
environment: {kind: table, height: 0.568, distance: 0.372}
method: ellipsoid
