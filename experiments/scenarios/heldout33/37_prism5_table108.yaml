# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 37_prism5_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/37_prism5.stl, mass: 0.055, xy: [0.51, -0.261], yaw: 0.634, max_regions: 1}
environment: {kind: table, height: 1.082, distance: 0.357}
method: ellipsoid
