# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 07_can_table078
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/07_can.obj, mass: 0.15, xy: [0.53, 0.058], yaw: 3.682, max_regions: 1}
environment: {kind: table, height: 0.78, distance: 0.331}
method: ellipsoid
