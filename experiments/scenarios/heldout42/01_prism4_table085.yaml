# Held out (forty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 46) from the distributions stated in its docstring.
name: 01_prism4_table085
robot: talos_hdh
object: {name: experiments/scenarios/heldout42/meshes/01_prism4.stl, mass: 0.249, xy: [0.497, -0.115], yaw: 0.679, max_regions: 1}
environment: {kind: table, height: 0.852, distance: 0.28}
method: ellipsoid
