# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 00_prism4_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/00_prism4.obj, mass: 0.272, xy: [0.472, -0.191], yaw: 1.616, max_regions: 1}
environment: {kind: table, height: 0.661, distance: 0.291}
method: ellipsoid
