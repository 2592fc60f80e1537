# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 02_can_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/02_can.obj, mass: 0.476, xy: [0.51, -0.083], yaw: 6.211, max_regions: 1}
environment: {kind: table, height: 0.541, distance: 0.317}
method: ellipsoid
