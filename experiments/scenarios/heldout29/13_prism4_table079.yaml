# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 13_prism4_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/13_prism4.obj, mass: 0.091, xy: [0.542, -0.16], yaw: 4.65, max_regions: 1}
environment: {kind: table, height: 0.793, distance: 0.365}
method: ellipsoid
