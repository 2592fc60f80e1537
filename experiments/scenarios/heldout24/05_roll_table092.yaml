# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 05_roll_table092
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/05_roll.obj, mass: 0.114, xy: [0.528, 0.064], yaw: 1.361, max_regions: 1}
environment: {kind: table, height: 0.92, distance: 0.336}
method: ellipsoid
