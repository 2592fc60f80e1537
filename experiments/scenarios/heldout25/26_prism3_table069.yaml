# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 26_prism3_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/26_prism3.obj, mass: 0.126, xy: [0.414, 0.076], yaw: 3.021, max_regions: 1}
environment: {kind: table, height: 0.691, distance: 0.316}
method: ellipsoid
