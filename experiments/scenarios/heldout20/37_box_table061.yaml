# Held out (twentieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 24) from the distributions stated in its docstring.
name: 37_box_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout20/meshes/37_box.obj, mass: 0.141, xy: [0.455, -0.103], yaw: 6.211, max_regions: 1}
environment: {kind: table, height: 0.61, distance: 0.326}
method: ellipsoid
