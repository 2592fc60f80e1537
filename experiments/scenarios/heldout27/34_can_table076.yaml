# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 34_can_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/34_can.obj, mass: 0.278, xy: [0.461, 0.134], yaw: 0.156, max_regions: 1}
environment: {kind: table, height: 0.756, distance: 0.309}
method: ellipsoid
