# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 19_sphere_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/19_sphere.obj, mass: 0.127, xy: [0.508, 0.079], yaw: 1.274, max_regions: 1}
environment: {kind: table, height: 0.585, distance: 0.377}
method: ellipsoid
