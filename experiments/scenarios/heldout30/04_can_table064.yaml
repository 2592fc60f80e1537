# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 04_can_table064
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/04_can.stl, mass: 0.09, xy: [0.41, 0.057], yaw: 1.502, max_regions: 1}
environment: {kind: table, height: 0.638, distance: 0.282}
method: ellipsoid
