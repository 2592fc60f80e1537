# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 26_roll_table102
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/26_roll.obj, mass: 0.173, xy: [0.48, 0.1], yaw: 4.454, max_regions: 1}
environment: {kind: table, height: 1.02, distance: 0.341}
method: ellipsoid
