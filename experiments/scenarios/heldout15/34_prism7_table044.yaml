# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 34_prism7_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/34_prism7.obj, mass: 0.451, xy: [0.446, 0.058], yaw: 3.826, max_regions: 1}
environment: {kind: table, height: 0.445, distance: 0.29}
method: ellipsoid
