# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 14_capsule_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/14_capsule.stl, mass: 0.176, xy: [0.415, -0.128], yaw: 2.309, max_regions: 1}
environment: {kind: table, height: 0.562, distance: 0.324}
method: ellipsoid
