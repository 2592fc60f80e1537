# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 29_prism5_table051
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/29_prism5.stl, mass: 0.322, xy: [0.454, -0.149], yaw: 1.759, max_regions: 1}
environment: {kind: table, height: 0.511, distance: 0.329}
method: ellipsoid
