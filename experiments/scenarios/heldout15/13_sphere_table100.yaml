# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 13_sphere_table100
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/13_sphere.obj, mass: 0.418, xy: [0.456, 0.01], yaw: 4.92, max_regions: 1}
environment: {kind: table, height: 0.995, distance: 0.346}
method: ellipsoid
