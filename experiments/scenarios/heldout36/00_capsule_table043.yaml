# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 00_capsule_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/00_capsule.obj, mass: 0.363, xy: [0.448, -0.205], yaw: 4.877, max_regions: 1}
environment: {kind: table, height: 0.43, distance: 0.285}
method: ellipsoid
