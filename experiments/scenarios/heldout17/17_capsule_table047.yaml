# Held out (seventeenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 21) from the distributions stated in its docstring.
name: 17_capsule_table047
robot: talos_hdh
object: {name: experiments/scenarios/heldout17/meshes/17_capsule.stl, mass: 0.245, xy: [0.51, -0.078], yaw: 1.987, max_regions: 1}
environment: {kind: table, height: 0.467, distance: 0.285}
method: ellipsoid
