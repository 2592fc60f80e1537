# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 37_can_table065
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/37_can.obj, mass: 0.167, xy: [0.405, -0.16], yaw: 3.292, max_regions: 1}
environment: {kind: table, height: 0.647, distance: 0.334}
method: ellipsoid
