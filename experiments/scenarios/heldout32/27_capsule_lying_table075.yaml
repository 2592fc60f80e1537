# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 27_capsule_lying_table075
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/27_capsule_lying.obj, mass: 0.187, xy: [0.516, 0.1], yaw: 3.777, max_regions: 1}
environment: {kind: table, height: 0.747, distance: 0.331}
method: ellipsoid
