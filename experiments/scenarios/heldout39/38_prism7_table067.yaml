# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 38_prism7_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/38_prism7.obj, mass: 0.166, xy: [0.517, 0.079], yaw: 4.856, max_regions: 1}
environment: {kind: table, height: 0.67, distance: 0.379}
method: ellipsoid
