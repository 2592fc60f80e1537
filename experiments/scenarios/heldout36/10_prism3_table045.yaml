# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 10_prism3_table045
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/10_prism3.obj, mass: 0.03, xy: [0.492, 0.011], yaw: 6.035, max_regions: 1}
environment: {kind: table, height: 0.453, distance: 0.356}
method: ellipsoid
