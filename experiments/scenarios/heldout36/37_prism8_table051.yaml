# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 37_prism8_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/37_prism8.obj, mass: 0.057, xy: [0.432, 0.016], yaw: 0.334, max_regions: 1}
environment: {kind: table, height: 0.51, distance: 0.323}
method: ellipsoid
