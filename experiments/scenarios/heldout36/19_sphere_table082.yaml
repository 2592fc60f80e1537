# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 19_sphere_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/19_sphere.obj, mass: 0.119, xy: [0.42, 0.121], yaw: 5.423, max_regions: 1}
environment: {kind: table, height: 0.82, distance: 0.297}
method: ellipsoid
