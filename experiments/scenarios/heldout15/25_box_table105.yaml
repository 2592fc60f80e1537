# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 25_box_table105
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/25_box.obj, mass: 0.079, xy: [0.514, 0.086], yaw: 0.862, max_regions: 1}
environment: {kind: table, height: 1.054, distance: 0.303}
method: ellipsoid
