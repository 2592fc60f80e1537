# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 19_roll_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/19_roll.obj, mass: 0.164, xy: [0.458, 0.131], yaw: 1.986, max_regions: 1}
environment: {kind: table, height: 0.577, distance: 0.302}
method: ellipsoid
