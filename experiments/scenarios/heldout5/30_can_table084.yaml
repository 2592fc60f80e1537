# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 30_can_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/30_can.stl, mass: 0.248, xy: [0.438, -0.048], yaw: 5.934, max_regions: 1}
environment: {kind: table, height: 0.844, distance: 0.336}
method: ellipsoid
