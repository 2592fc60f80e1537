# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 14_prism6_table061
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/14_prism6.stl, mass: 0.467, xy: [0.427, 0.131], yaw: 3.687, max_regions: 1}
environment: {kind: table, height: 0.608, distance: 0.296}
method: ellipsoid
