# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 31_capsule_lying_table103
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/31_capsule_lying.stl, mass: 0.164, xy: [0.502, -0.112], yaw: 2.451, max_regions: 1}
environment: {kind: table, height: 1.032, distance: 0.307}
method: ellipsoid
