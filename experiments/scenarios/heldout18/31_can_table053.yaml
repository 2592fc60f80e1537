# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 31_can_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/31_can.obj, mass: 0.848, xy: [0.489, 0.036], yaw: 2.141, max_regions: 1}
environment: {kind: table, height: 0.53, distance: 0.367}
method: ellipsoid
