# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 06_prism5_table107
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/06_prism5.stl, mass: 0.274, xy: [0.511, 0.104], yaw: 4.441, max_regions: 1}
environment: {kind: table, height: 1.074, distance: 0.374}
method: ellipsoid
