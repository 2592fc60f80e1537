# Held out (thirteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 16) from the distributions stated in its docstring.
name: 23_capsule_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout13/meshes/23_capsule.obj, mass: 0.103, xy: [0.484, -0.24], yaw: 3.527, max_regions: 1}
environment: {kind: table, height: 0.786, distance: 0.32}
method: ellipsoid
