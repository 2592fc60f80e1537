# Held out (forty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 45) from the distributions stated in its docstring.
name: 26_sphere_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout41/meshes/26_sphere.obj, mass: 0.169, xy: [0.488, -0.064], yaw: 1.257, max_regions: 1}
environment: {kind: table, height: 0.596, distance: 0.338}
method: ellipsoid
