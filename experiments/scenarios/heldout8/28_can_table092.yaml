# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 28_can_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/28_can.obj, mass: 0.781, xy: [0.509, -0.219], yaw: 1.712, max_regions: 1}
environment: {kind: table, height: 0.919, distance: 0.311}
method: ellipsoid
