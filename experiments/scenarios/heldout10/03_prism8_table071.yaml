# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 03_prism8_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/03_prism8.stl, mass: 0.141, xy: [0.455, -0.049], yaw: 2.88, max_regions: 1}
environment: {kind: table, height: 0.71, distance: 0.329}
method: ellipsoid
