# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 11_can_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/11_can.obj, mass: 0.109, xy: [0.513, -0.25], yaw: 3.268, max_regions: 1}
environment: {kind: table, height: 0.845, distance: 0.364}
method: ellipsoid
