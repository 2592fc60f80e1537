# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 15_can_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/15_can.obj, mass: 0.276, xy: [0.502, 0.049], yaw: 5.421, max_regions: 1}
environment: {kind: table, height: 0.477, distance: 0.284}
method: ellipsoid
