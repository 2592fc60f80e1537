# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 23_can_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/23_can.obj, mass: 0.372, xy: [0.516, 0.088], yaw: 5.467, max_regions: 1}
environment: {kind: table, height: 0.689, distance: 0.307}
method: ellipsoid
