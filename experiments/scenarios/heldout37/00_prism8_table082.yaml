# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 00_prism8_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/00_prism8.obj, mass: 0.186, xy: [0.493, 0.03], yaw: 5.41, max_regions: 1}
environment: {kind: table, height: 0.822, distance: 0.314}
method: ellipsoid
