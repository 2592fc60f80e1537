# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 13_prism8_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/13_prism8.stl, mass: 0.19, xy: [0.449, -0.195], yaw: 0.813, max_regions: 1}
environment: {kind: table, height: 0.838, distance: 0.377}
method: ellipsoid
