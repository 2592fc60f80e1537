# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 18_box_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/18_box.obj, mass: 0.294, xy: [0.53, 0.124], yaw: 3.837, max_regions: 1}
environment: {kind: table, height: 0.638, distance: 0.306}
method: ellipsoid
