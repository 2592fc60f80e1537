# Held out (fourteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 18) from the distributions stated in its docstring.
name: 04_roll_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout14/meshes/04_roll.obj, mass: 0.245, xy: [0.547, -0.02], yaw: 3.008, max_regions: 1}
environment: {kind: table, height: 0.69, distance: 0.328}
method: ellipsoid
