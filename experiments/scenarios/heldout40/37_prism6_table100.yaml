# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 37_prism6_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/37_prism6.stl, mass: 0.23, xy: [0.493, -0.209], yaw: 0.834, max_regions: 1}
environment: {kind: table, height: 1.003, distance: 0.352}
method: ellipsoid
