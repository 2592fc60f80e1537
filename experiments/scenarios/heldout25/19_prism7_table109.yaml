# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 19_prism7_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/19_prism7.obj, mass: 0.286, xy: [0.429, -0.147], yaw: 0.027, max_regions: 1}
environment: {kind: table, height: 1.088, distance: 0.318}
method: ellipsoid
