# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 35_prism6_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/35_prism6.stl, mass: 0.316, xy: [0.477, -0.195], yaw: 1.948, max_regions: 1}
environment: {kind: table, height: 0.957, distance: 0.375}
method: ellipsoid
