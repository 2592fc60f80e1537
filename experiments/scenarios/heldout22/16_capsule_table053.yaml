# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 16_capsule_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/16_capsule.obj, mass: 0.183, xy: [0.526, -0.215], yaw: 0.665, max_regions: 1}
environment: {kind: table, height: 0.533, distance: 0.368}
method: ellipsoid
