# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 14_roll_table071
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/14_roll.obj, mass: 0.462, xy: [0.484, 0.068], yaw: 5.329, max_regions: 1}
environment: {kind: table, height: 0.709, distance: 0.324}
method: ellipsoid
