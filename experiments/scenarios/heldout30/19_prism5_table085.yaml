# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 19_prism5_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/19_prism5.obj, mass: 0.22, xy: [0.454, -0.173], yaw: 0.985, max_regions: 1}
environment: {kind: table, height: 0.851, distance: 0.29}
method: ellipsoid
