# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 12_roll_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/12_roll.obj, mass: 0.203, xy: [0.488, 0.095], yaw: 4.743, max_regions: 1}
environment: {kind: table, height: 0.713, distance: 0.302}
method: ellipsoid
