# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 20_capsule_lying_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/20_capsule_lying.obj, mass: 0.424, xy: [0.507, -0.112], yaw: 6.048, max_regions: 1}
environment: {kind: table, height: 0.777, distance: 0.338}
method: ellipsoid
