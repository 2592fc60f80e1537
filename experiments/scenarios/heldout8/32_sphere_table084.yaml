# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 32_sphere_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/32_sphere.stl, mass: 0.035, xy: [0.474, 0.014], yaw: 0.825, max_regions: 1}
environment: {kind: table, height: 0.843, distance: 0.315}
method: ellipsoid
