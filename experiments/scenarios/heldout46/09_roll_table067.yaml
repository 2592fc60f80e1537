# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 09_roll_table067
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/09_roll.stl, mass: 0.06, xy: [0.463, 0.06], yaw: 4.588, max_regions: 1}
environment: {kind: table, height: 0.673, distance: 0.331}
method: ellipsoid
