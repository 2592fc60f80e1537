# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 14_sphere_table087
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/14_sphere.obj, mass: 0.19, xy: [0.408, -0.263], yaw: 1.672, max_regions: 1}
environment: {kind: table, height: 0.868, distance: 0.293}
method: ellipsoid
