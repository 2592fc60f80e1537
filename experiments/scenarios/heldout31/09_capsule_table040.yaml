# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 09_capsule_table040
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/09_capsule.stl, mass: 0.097, xy: [0.541, -0.274], yaw: 2.676, max_regions: 1}
environment: {kind: table, height: 0.401, distance: 0.368}
method: ellipsoid
