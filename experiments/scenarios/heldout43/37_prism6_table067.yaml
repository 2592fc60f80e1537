# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 37_prism6_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/37_prism6.stl, mass: 0.119, xy: [0.476, -0.269], yaw: 0.353, max_regions: 1}
environment: {kind: table, height: 0.67, distance: 0.282}
method: ellipsoid
