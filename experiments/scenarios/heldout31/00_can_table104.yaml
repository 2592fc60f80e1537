# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 00_can_table104
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/00_can.obj, mass: 0.178, xy: [0.536, 0.066], yaw: 1.023, max_regions: 1}
environment: {kind: table, height: 1.036, distance: 0.361}
method: ellipsoid
