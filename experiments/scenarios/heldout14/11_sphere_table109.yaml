# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 11_sphere_table109
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/11_sphere.obj, mass: 0.178, xy: [0.467, 0.14], yaw: 4.155, max_regions: 1}
environment: {kind: table, height: 1.087, distance: 0.289}
method: ellipsoid
