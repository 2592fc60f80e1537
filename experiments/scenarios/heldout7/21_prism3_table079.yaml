# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 21_prism3_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/21_prism3.obj, mass: 0.133, xy: [0.539, -0.247], yaw: 4.503, max_regions: 1}
environment: {kind: table, height: 0.787, distance: 0.321}
method: ellipsoid
