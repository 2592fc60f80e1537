# Held out (eighteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 22) from the distributions stated in its docstring.
name: 05_capsule_lying_table073
robot: talos_hdh
object: {name: experiments/scenarios/heldout18/meshes/05_capsule_lying.obj, mass: 0.172, xy: [0.498, -0.046], yaw: 1.064, max_regions: 1}
environment: {kind: table, height: 0.727, distance: 0.35}
method: ellipsoid
