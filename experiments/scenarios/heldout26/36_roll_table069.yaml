# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 36_roll_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/36_roll.obj, mass: 0.295, xy: [0.5, -0.134], yaw: 2.144, max_regions: 1}
environment: {kind: table, height: 0.687, distance: 0.345}
method: ellipsoid
