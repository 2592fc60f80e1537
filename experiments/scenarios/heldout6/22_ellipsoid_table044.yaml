# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 22_ellipsoid_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/22_ellipsoid.stl, mass: 0.166, xy: [0.522, -0.142], yaw: 3.255, max_regions: 1}
environment: {kind: table, height: 0.44, distance: 0.335}
method: ellipsoid
