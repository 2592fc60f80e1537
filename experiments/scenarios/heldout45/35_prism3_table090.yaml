# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 35_prism3_table090
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/35_prism3.stl, mass: 0.316, xy: [0.466, -0.213], yaw: 4.43, max_regions: 1}
environment: {kind: table, height: 0.902, distance: 0.304}
method: ellipsoid
