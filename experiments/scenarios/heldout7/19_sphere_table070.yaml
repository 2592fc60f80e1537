# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 19_sphere_table070
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/19_sphere.obj, mass: 0.204, xy: [0.44, 0.121], yaw: 0.681, max_regions: 1}
environment: {kind: table, height: 0.703, distance: 0.356}
method: ellipsoid
