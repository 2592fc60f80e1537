# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 06_can_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/06_can.obj, mass: 0.118, xy: [0.427, -0.195], yaw: 2.632, max_regions: 1}
environment: {kind: table, height: 0.549, distance: 0.287}
method: ellipsoid
