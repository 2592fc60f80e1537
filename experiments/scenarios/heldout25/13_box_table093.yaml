# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 13_box_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/13_box.obj, mass: 0.265, xy: [0.464, -0.012], yaw: 3.694, max_regions: 1}
environment: {kind: table, height: 0.933, distance: 0.339}
method: ellipsoid
