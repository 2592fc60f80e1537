# Held out (thirty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 36) from the distributions stated in its docstring.
name: 39_capsule_lying_table091
robot: talos_hdh
object: {name: experiments/scenarios/heldout32/meshes/39_capsule_lying.stl, mass: 0.138, xy: [0.495, -0.191], yaw: 2.435, max_regions: 1}
environment: {kind: table, height: 0.91, distance: 0.303}
method: ellipsoid
