# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 16_prism6_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/16_prism6.stl, mass: 0.124, xy: [0.497, 0.073], yaw: 4.249, max_regions: 1}
environment: {kind: table, height: 0.812, distance: 0.325}
method: ellipsoid
