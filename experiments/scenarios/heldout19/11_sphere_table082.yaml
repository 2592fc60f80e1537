# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 11_sphere_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/11_sphere.obj, mass: 0.087, xy: [0.491, 0.107], yaw: 2.452, max_regions: 1}
environment: {kind: table, height: 0.815, distance: 0.298}
method: ellipsoid
