# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 22_sphere_table094
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/22_sphere.obj, mass: 0.176, xy: [0.471, -0.104], yaw: 5.593, max_regions: 1}
environment: {kind: table, height: 0.94, distance: 0.35}
method: ellipsoid
