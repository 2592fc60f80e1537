# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 22_prism7_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/22_prism7.obj, mass: 0.27, xy: [0.544, 0.011], yaw: 1.795, max_regions: 1}
environment: {kind: table, height: 0.904, distance: 0.375}
method: ellipsoid
