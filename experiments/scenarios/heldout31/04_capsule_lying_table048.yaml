# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 04_capsule_lying_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/04_capsule_lying.stl, mass: 0.391, xy: [0.544, 0.141], yaw: 1.282, max_regions: 1}
environment: {kind: table, height: 0.485, distance: 0.366}
method: ellipsoid
