# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 21_capsule_lying_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/21_capsule_lying.obj, mass: 0.196, xy: [0.538, -0.183], yaw: 6.24, max_regions: 1}
environment: {kind: table, height: 1.012, distance: 0.323}
method: ellipsoid
