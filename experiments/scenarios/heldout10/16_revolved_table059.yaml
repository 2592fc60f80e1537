# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 16_revolved_table059
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/16_revolved.stl, mass: 0.325, xy: [0.472, -0.129], yaw: 1.889, max_regions: 3}
environment: {kind: table, height: 0.593, distance: 0.329}
method: ellipsoid
