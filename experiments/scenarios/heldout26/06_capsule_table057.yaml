# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 06_capsule_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/06_capsule.obj, mass: 0.382, xy: [0.462, -0.109], yaw: 1.164, max_regions: 1}
environment: {kind: table, height: 0.572, distance: 0.311}
method: ellipsoid
