# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 30_capsule_lying_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/30_capsule_lying.stl, mass: 0.042, xy: [0.42, -0.152], yaw: 4.358, max_regions: 1}
environment: {kind: table, height: 1.066, distance: 0.3}
method: ellipsoid
