# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 30_prism5_table049
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/30_prism5.obj, mass: 0.109, xy: [0.51, 0.047], yaw: 2.309, max_regions: 1}
environment: {kind: table, height: 0.488, distance: 0.351}
method: ellipsoid
