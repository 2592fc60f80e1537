# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 08_sphere_table076
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/08_sphere.obj, mass: 0.526, xy: [0.519, 0.115], yaw: 1.781, max_regions: 1}
environment: {kind: table, height: 0.758, distance: 0.337}
method: ellipsoid
