# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 18_capsule_table101
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/18_capsule.obj, mass: 0.106, xy: [0.495, 0.029], yaw: 2.188, max_regions: 1}
environment: {kind: table, height: 1.01, distance: 0.363}
method: ellipsoid
