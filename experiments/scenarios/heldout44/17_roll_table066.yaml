# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 17_roll_table066
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/17_roll.stl, mass: 0.057, xy: [0.493, -0.176], yaw: 0.538, max_regions: 1}
environment: {kind: table, height: 0.661, distance: 0.372}
method: ellipsoid
