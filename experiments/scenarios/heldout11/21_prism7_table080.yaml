# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 21_prism7_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/21_prism7.obj, mass: 0.146, xy: [0.446, -0.226], yaw: 4.309, max_regions: 1}
environment: {kind: table, height: 0.798, distance: 0.311}
method: ellipsoid
