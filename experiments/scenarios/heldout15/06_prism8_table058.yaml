# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 06_prism8_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/06_prism8.stl, mass: 0.1, xy: [0.482, 0.139], yaw: 3.893, max_regions: 1}
environment: {kind: table, height: 0.581, distance: 0.35}
method: ellipsoid
