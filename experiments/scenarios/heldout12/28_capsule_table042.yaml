# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 28_capsule_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/28_capsule.stl, mass: 0.101, xy: [0.445, 0.144], yaw: 5.844, max_regions: 1}
environment: {kind: table, height: 0.424, distance: 0.325}
method: ellipsoid
