# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 16_roll_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/16_roll.stl, mass: 0.276, xy: [0.485, -0.116], yaw: 4.284, max_regions: 1}
environment: {kind: table, height: 0.793, distance: 0.332}
method: ellipsoid
