# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 04_can_table042
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/04_can.stl, mass: 0.323, xy: [0.465, -0.043], yaw: 2.632, max_regions: 1}
environment: {kind: table, height: 0.42, distance: 0.37}
method: ellipsoid
