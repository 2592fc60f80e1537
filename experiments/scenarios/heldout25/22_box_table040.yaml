# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 22_box_table040
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/22_box.obj, mass: 0.112, xy: [0.515, 0.06], yaw: 5.82, max_regions: 1}
environment: {kind: table, height: 0.404, distance: 0.377}
method: ellipsoid
