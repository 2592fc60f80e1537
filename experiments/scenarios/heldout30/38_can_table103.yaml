# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 38_can_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/38_can.obj, mass: 0.134, xy: [0.542, -0.017], yaw: 0.001, max_regions: 1}
environment: {kind: table, height: 1.029, distance: 0.294}
method: ellipsoid
