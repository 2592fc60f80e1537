# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 25_prism6_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/25_prism6.obj, mass: 0.147, xy: [0.48, -0.038], yaw: 4.803, max_regions: 1}
environment: {kind: table, height: 1.039, distance: 0.299}
method: ellipsoid
