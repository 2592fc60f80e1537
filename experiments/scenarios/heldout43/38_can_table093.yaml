# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 38_can_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/38_can.obj, mass: 0.22, xy: [0.541, 0.064], yaw: 5.969, max_regions: 1}
environment: {kind: table, height: 0.926, distance: 0.332}
method: ellipsoid
