# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 17_roll_table077
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/17_roll.stl, mass: 0.484, xy: [0.48, 0.081], yaw: 1.902, max_regions: 1}
environment: {kind: table, height: 0.773, distance: 0.349}
method: ellipsoid
