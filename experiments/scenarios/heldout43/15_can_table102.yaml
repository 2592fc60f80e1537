# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 15_can_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/15_can.obj, mass: 0.09, xy: [0.547, 0.044], yaw: 4.757, max_regions: 1}
environment: {kind: table, height: 1.023, distance: 0.366}
method: ellipsoid
