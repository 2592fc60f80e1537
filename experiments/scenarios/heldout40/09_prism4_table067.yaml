# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 09_prism4_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/09_prism4.obj, mass: 0.125, xy: [0.466, -0.091], yaw: 0.054, max_regions: 1}
environment: {kind: table, height: 0.667, distance: 0.369}
method: ellipsoid
