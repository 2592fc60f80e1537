# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 03_prism3_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/03_prism3.obj, mass: 0.295, xy: [0.515, 0.023], yaw: 4.061, max_regions: 1}
environment: {kind: table, height: 1.026, distance: 0.284}
method: ellipsoid
