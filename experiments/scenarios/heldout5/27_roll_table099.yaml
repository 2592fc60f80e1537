# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 27_roll_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/27_roll.stl, mass: 0.143, xy: [0.516, -0.18], yaw: 0.934, max_regions: 1}
environment: {kind: table, height: 0.987, distance: 0.314}
method: ellipsoid
