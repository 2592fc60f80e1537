# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 29_prism4_table099
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/29_prism4.stl, mass: 0.047, xy: [0.474, 0.067], yaw: 5.675, max_regions: 1}
environment: {kind: table, height: 0.992, distance: 0.293}
method: ellipsoid
