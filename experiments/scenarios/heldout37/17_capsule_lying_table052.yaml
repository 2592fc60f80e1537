# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 17_capsule_lying_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/17_capsule_lying.obj, mass: 0.101, xy: [0.461, 0.133], yaw: 1.282, max_regions: 1}
environment: {kind: table, height: 0.515, distance: 0.329}
method: ellipsoid
