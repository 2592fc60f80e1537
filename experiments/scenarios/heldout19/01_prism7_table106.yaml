# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 01_prism7_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/01_prism7.stl, mass: 0.16, xy: [0.423, 0.011], yaw: 4.041, max_regions: 1}
environment: {kind: table, height: 1.059, distance: 0.304}
method: ellipsoid
