# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 02_capsule_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/02_capsule.obj, mass: 0.474, xy: [0.476, -0.144], yaw: 0.293, max_regions: 1}
environment: {kind: table, height: 0.819, distance: 0.298}
method: ellipsoid
