# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 31_prism4_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/31_prism4.obj, mass: 0.16, xy: [0.417, -0.157], yaw: 1.113, max_regions: 1}
environment: {kind: table, height: 0.751, distance: 0.341}
method: ellipsoid
