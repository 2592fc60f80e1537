# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 07_capsule_lying_table096
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/07_capsule_lying.obj, mass: 0.216, xy: [0.511, 0.03], yaw: 0.51, max_regions: 1}
environment: {kind: table, height: 0.958, distance: 0.369}
method: ellipsoid
