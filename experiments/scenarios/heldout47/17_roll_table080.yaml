# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 17_roll_table080
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/17_roll.obj, mass: 0.117, xy: [0.481, -0.025], yaw: 4.864, max_regions: 1}
environment: {kind: table, height: 0.799, distance: 0.365}
method: ellipsoid
