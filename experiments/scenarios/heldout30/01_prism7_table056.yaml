# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 01_prism7_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/01_prism7.stl, mass: 0.467, xy: [0.498, -0.265], yaw: 1.176, max_regions: 1}
environment: {kind: table, height: 0.555, distance: 0.335}
method: ellipsoid
