# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 04_can_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/04_can.obj, mass: 0.317, xy: [0.488, -0.285], yaw: 2.593, max_regions: 1}
environment: {kind: table, height: 1.08, distance: 0.339}
method: ellipsoid
