# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 17_can_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/17_can.obj, mass: 0.301, xy: [0.523, -0.056], yaw: 4.45, max_regions: 1}
environment: {kind: table, height: 1.065, distance: 0.304}
method: ellipsoid
