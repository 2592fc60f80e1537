# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 29_roll_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/29_roll.stl, mass: 0.099, xy: [0.473, 0.007], yaw: 4.931, max_regions: 1}
environment: {kind: table, height: 0.605, distance: 0.345}
method: ellipsoid
